// The racers' colours (lane 1 is the run itself, drawn by the renderer; lanes 2–4 are the
// ghosts of a ghost race) and their number. Shared by the race panel and the ghost overlay.

/** At most this many agents race (rato_session::race::MAX_RACERS). */
export const MAX_RACERS = 4;

export const RACER_COLOURS = ["#1f6feb", "rgba(255, 212, 59, 0.95)", "rgba(21, 170, 191, 0.95)", "rgba(230, 73, 128, 0.95)"];
