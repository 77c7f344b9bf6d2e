// The UI's explicit state machine (as PathFinding.js documents its controller). Every user
// command goes through `send`; an illegal transition is logged and ignored.
//
//   Idle ──play──▶ Running ──pause──▶ Paused ──play──▶ Running
//   Idle/Paused ──step──▶ Paused          Running/Paused ──finish──▶ Finished
//   any ──reset / load──▶ Idle            Idle/Paused/Finished ──edit──▶ Editing ──done──▶ Idle

export type Mode = "Idle" | "Running" | "Paused" | "Editing" | "Finished";
export type Command = "play" | "pause" | "step" | "reset" | "load" | "finish" | "edit" | "done" | "seek";

const TABLE: Record<Mode, Partial<Record<Command, Mode>>> = {
  Idle: { play: "Running", step: "Paused", reset: "Idle", load: "Idle", edit: "Editing", finish: "Finished", seek: "Paused" },
  Running: { pause: "Paused", finish: "Finished", reset: "Idle", load: "Idle", seek: "Paused" },
  Paused: { play: "Running", step: "Paused", finish: "Finished", reset: "Idle", load: "Idle", edit: "Editing", seek: "Paused" },
  Finished: { reset: "Idle", load: "Idle", edit: "Editing", seek: "Paused" },
  Editing: { done: "Idle", load: "Idle" },
};

export type Listener = (to: Mode, from: Mode, cmd: Command) => void;

export class Controller {
  private current: Mode = "Idle";
  private readonly listeners: Listener[] = [];

  get mode(): Mode {
    return this.current;
  }

  /** Whether `cmd` is legal now. */
  can(cmd: Command): boolean {
    return TABLE[this.current][cmd] !== undefined;
  }

  /** Applies `cmd`; returns false (and logs) when it is illegal in the current mode. */
  send(cmd: Command): boolean {
    const to = TABLE[this.current][cmd];
    if (to === undefined) {
      console.info(`controller: ignored '${cmd}' in ${this.current}`);
      return false;
    }
    const from = this.current;
    this.current = to;
    for (const l of this.listeners) l(to, from, cmd);
    return true;
  }

  onChange(l: Listener): void {
    this.listeners.push(l);
  }
}
