// Ready agents for the code panel, in both languages: a left-hand wall follower (reaches the
// default maze's target) and a minimal explorer that marks the cells it has visited. Both move
// cell by cell: the compass gives the heading, CiberRato's motor model (each wheel's output is
// the mean of the command and the previous output) gives the distance travelled.
import type { Language } from "../user/api";

export interface Template {
  id: string;
  label: string;
  language: Language;
  code: string;
}

const JS_WALL_FOLLOWER = `// Left-hand wall follower: from cell centre to cell centre, keep a hand on the left wall.
// step(m) gets one cycle's Measures and returns the motor powers (and LEDs) for the next one.
// m.ir[0] front, m.ir[1] left (+60°), m.ir[2] right (−60°), m.ir[3] back: about 1 / distance.
const FRONT = 0, LEFT = 1, RIGHT = 2;
const CELL = 2;          // a maze cell is 2 units wide
const OPEN = 1.7;        // a reading below this (mean of the last 3): no wall on that side
const CENTRE_GAP = 0.4;  // front sensor to the wall ahead when the robot is at a cell centre
const SPEED = 0.12;      // motor power when driving (the limit is 0.15)

let heading = 0;         // wanted heading, degrees (a multiple of 90)
let mode = "decide";     // decide -> turn -> drive -> decide ...
let travelled = 0;       // units driven since the last cell centre
let cmd = [0, 0];        // the last command sent
let out = [0, 0];        // each motor's output: (command + previous output) / 2
let cell = [0, 0];       // the cell we are in, counted from the start cell
let recent = [];         // the last 3 IR readings (the robot is nearly still when it decides)
let done = false;

export function init(info) {
  heading = 0;
}

export function step(m) {
  // The motors moved us by the mean of their outputs during the cycle that just ended.
  out = [(cmd[0] + out[0]) / 2, (cmd[1] + out[1]) / 2];
  travelled += (out[0] + out[1]) / 2;
  if (m.time === 0) heading = snap(m.compass ?? 0);
  if (done || m.ground === 0) {
    done = true;
    return send(0, 0, { visiting: true, end: true });
  }
  const compass = m.compass ?? heading;
  const ir = (i) => m.ir[i] ?? 0;
  recent = [...recent.slice(-2), m.ir.map((v) => v ?? 0)];
  const mean = (i) => recent.reduce((s, r) => s + r[i], 0) / recent.length;
  if (mode === "decide") {
    draw.cell(cell[0] * CELL, cell[1] * CELL, "rgba(66, 135, 245, 0.35)");
    if (mean(LEFT) < OPEN) heading += 90;         // left is open: turn left
    else if (mean(FRONT) < OPEN) heading += 0;    // else straight on
    else if (mean(RIGHT) < OPEN) heading -= 90;   // else right
    else heading += 180;                          // dead end: turn back
    heading = wrap(heading);
    mode = "turn";
  }
  if (mode === "turn") {
    const err = wrap(heading - compass);
    if (Math.abs(err) > 3 || Math.abs(out[1] - out[0]) > 0.02) {
      const w = clamp((err * Math.PI) / 180 * 0.25, -0.08, 0.08);
      return send(-w, w);
    }
    mode = "drive";
    travelled = 0;
  }
  // Drive: hold the heading, keep off the side walls, stop at the next cell centre.
  const lin = (out[0] + out[1]) / 2;
  // Stop commanding when the robot will coast (by about \`lin\`) onto the centre: by distance,
  // or by the wall ahead when there is one (it corrects the distance travelled).
  const wallAhead = ir(FRONT) > 1.6 && 1 / ir(FRONT) - CENTRE_GAP <= lin;
  if (travelled + lin >= CELL || wallAhead) {
    const a = (heading * Math.PI) / 180;
    cell = [cell[0] + Math.round(Math.cos(a)), cell[1] + Math.round(Math.sin(a))];
    mode = "decide";
    return send(0, 0);
  }
  let rot = ((wrap(heading - compass) * Math.PI) / 180) * 0.3;
  if (ir(LEFT) > OPEN && ir(RIGHT) > OPEN) rot += 0.02 * (ir(RIGHT) - ir(LEFT));
  return send(SPEED - rot / 2, SPEED + rot / 2);
}

function send(left, right, leds = {}) {
  cmd = [clamp(left, -0.15, 0.15), clamp(right, -0.15, 0.15)];
  return { left: cmd[0], right: cmd[1], ...leds };
}
function wrap(deg) { return ((((deg + 180) % 360) + 360) % 360) - 180; }
function snap(deg) { return Math.round(deg / 90) * 90; }
function clamp(x, lo, hi) { return Math.max(lo, Math.min(hi, x)); }
`;

const JS_EXPLORER = `// Minimal explorer: visits the maze cell by cell, preferring cells it has not seen, and marks
// each visited cell with draw.cell (darker = visited more often). It stops on the target.
const FRONT = 0, LEFT = 1, RIGHT = 2;
const CELL = 2, OPEN = 1.7, CENTRE_GAP = 0.4, SPEED = 0.12;

let heading = 0, mode = "decide", travelled = 0, done = false, recent = [];
let cmd = [0, 0], out = [0, 0], cell = [0, 0];
const visits = new Map();   // "x,y" -> times visited
const trail = [[0, 0]];

export function step(m) {
  out = [(cmd[0] + out[0]) / 2, (cmd[1] + out[1]) / 2];
  travelled += (out[0] + out[1]) / 2;
  if (m.time === 0) heading = Math.round((m.compass ?? 0) / 90) * 90;
  if (done || m.ground === 0) {
    if (!done) draw.text(cell[0] * CELL, cell[1] * CELL + 1.2, "target!", "crimson");
    done = true;
    return send(0, 0, { visiting: true, end: true });
  }
  const compass = m.compass ?? heading;
  const ir = (i) => m.ir[i] ?? 0;
  recent = [...recent.slice(-2), m.ir.map((v) => v ?? 0)];
  const mean = (i) => recent.reduce((s, r) => s + r[i], 0) / recent.length;
  if (mode === "decide") {
    const key = cell.join(",");
    const n = (visits.get(key) ?? 0) + 1;
    visits.set(key, n);
    draw.cell(cell[0] * CELL, cell[1] * CELL, \`rgba(40, 170, 90, \${Math.min(0.8, 0.25 * n)})\`);
    // Open directions (relative turns), the least visited neighbour first, left before right.
    const options = [];
    if (mean(LEFT) < OPEN) options.push(90);
    if (mean(FRONT) < OPEN) options.push(0);
    if (mean(RIGHT) < OPEN) options.push(-90);
    if (options.length === 0) options.push(180);
    const score = (turn) => visits.get(next(wrap(heading + turn)).join(",")) ?? 0;
    options.sort((a, b) => score(a) - score(b));
    heading = wrap(heading + options[0]);
    mode = "turn";
  }
  if (mode === "turn") {
    const err = wrap(heading - compass);
    if (Math.abs(err) > 3 || Math.abs(out[1] - out[0]) > 0.02) {
      const w = Math.max(-0.08, Math.min(0.08, (err * Math.PI) / 180 * 0.25));
      return send(-w, w);
    }
    mode = "drive";
    travelled = 0;
  }
  const lin = (out[0] + out[1]) / 2;
  const wallAhead = ir(FRONT) > 1.6 && 1 / ir(FRONT) - CENTRE_GAP <= lin;
  if (travelled + lin >= CELL || wallAhead) {
    cell = next(heading);
    trail.push(cell.map((c) => c * CELL));
    draw.line(trail.slice(-2), "rgba(20, 90, 50, 0.9)");
    mode = "decide";
    return send(0, 0);
  }
  let rot = ((wrap(heading - compass) * Math.PI) / 180) * 0.3;
  if (ir(LEFT) > OPEN && ir(RIGHT) > OPEN) rot += 0.02 * (ir(RIGHT) - ir(LEFT));
  return send(SPEED - rot / 2, SPEED + rot / 2);
}

function next(h) {
  const a = (h * Math.PI) / 180;
  return [cell[0] + Math.round(Math.cos(a)), cell[1] + Math.round(Math.sin(a))];
}
function send(left, right, leds = {}) {
  cmd = [Math.max(-0.15, Math.min(0.15, left)), Math.max(-0.15, Math.min(0.15, right))];
  return { left: cmd[0], right: cmd[1], ...leds };
}
function wrap(deg) { return ((((deg + 180) % 360) + 360) % 360) - 180; }
`;

const PY_WALL_FOLLOWER = `# Left-hand wall follower in the CiberRato course client's style (mainRob.py).
# RatoLab's croblink talks to the simulator in this page: readSensors() waits for the next cycle.
import math
from croblink import *

FRONT, LEFT, RIGHT = 0, 1, 2
CELL = 2.0         # a maze cell is 2 units wide
OPEN = 1.7         # a reading below this (mean of the last 3): no wall there
CENTRE_GAP = 0.4   # front sensor to the wall ahead when the robot is at a cell centre
SPEED = 0.12


def wrap(deg):
    return (deg + 180.0) % 360.0 - 180.0


def clamp(x, lo, hi):
    return max(lo, min(hi, x))


class MyRob(CRobLinkAngs):
    def __init__(self, rob_name, rob_id, angles, host):
        CRobLinkAngs.__init__(self, rob_name, rob_id, angles, host)
        self.heading = 0.0
        self.cmd = [0.0, 0.0]
        self.out = [0.0, 0.0]
        self.travelled = 0.0
        self.cell = [0, 0]

    def send(self, left, right):
        self.cmd = [clamp(left, -0.15, 0.15), clamp(right, -0.15, 0.15)]
        self.driveMotors(self.cmd[0], self.cmd[1])

    def odometry(self):
        self.out = [(self.cmd[0] + self.out[0]) / 2, (self.cmd[1] + self.out[1]) / 2]
        self.travelled += (self.out[0] + self.out[1]) / 2

    def run(self):
        if self.status != 0:
            print("Connection refused or error")
            quit()
        self.readSensors()
        self.heading = round(self.measures.compass / 90.0) * 90.0
        mode = "decide"
        while True:
            m = self.measures
            if m.ground == 0:
                self.setVisitingLed(True)
                self.send(0, 0)
                self.finish()
                self.readSensors()
                continue
            ir = m.irSensor
            if mode == "decide":
                draw.cell(self.cell[0] * CELL, self.cell[1] * CELL, "rgba(66, 135, 245, 0.35)")
                if ir[LEFT] < OPEN:
                    self.heading += 90
                elif ir[FRONT] < OPEN:
                    pass
                elif ir[RIGHT] < OPEN:
                    self.heading -= 90
                else:
                    self.heading += 180
                self.heading = wrap(self.heading)
                mode = "turn"
            if mode == "turn":
                err = wrap(self.heading - m.compass)
                if abs(err) > 3 or abs(self.out[1] - self.out[0]) > 0.02:
                    w = clamp(math.radians(err) * 0.25, -0.08, 0.08)
                    self.send(-w, w)
                else:
                    mode = "drive"
                    self.travelled = 0.0
            if mode == "drive":
                lin = (self.out[0] + self.out[1]) / 2
                wall_ahead = ir[FRONT] > 1.6 and 1 / ir[FRONT] - CENTRE_GAP <= lin
                if self.travelled + lin >= CELL or wall_ahead:
                    a = math.radians(self.heading)
                    self.cell = [self.cell[0] + round(math.cos(a)), self.cell[1] + round(math.sin(a))]
                    mode = "decide"
                    self.send(0, 0)
                else:
                    rot = math.radians(wrap(self.heading - m.compass)) * 0.3
                    if ir[LEFT] > OPEN and ir[RIGHT] > OPEN:
                        rot += 0.02 * (ir[RIGHT] - ir[LEFT])
                    self.send(SPEED - rot / 2, SPEED + rot / 2)
            self.readSensors()
            self.odometry()


if __name__ == "__main__":
    rob = MyRob("pClient1", 1, [0.0, 60.0, -60.0, 180.0], "localhost")
    rob.run()
`;

const PY_EXPLORER = `# Minimal explorer (course client style): visits cells it has not seen first and marks each
# visited cell with draw.cell; stops on the target.
import math
from croblink import *

FRONT, LEFT, RIGHT = 0, 1, 2
CELL, OPEN, CENTRE_GAP, SPEED = 2.0, 1.7, 0.4, 0.12


def wrap(deg):
    return (deg + 180.0) % 360.0 - 180.0


def clamp(x, lo, hi):
    return max(lo, min(hi, x))


class Explorer(CRobLinkAngs):
    def __init__(self, rob_name, rob_id, angles, host):
        CRobLinkAngs.__init__(self, rob_name, rob_id, angles, host)
        self.cmd, self.out = [0.0, 0.0], [0.0, 0.0]
        self.travelled, self.cell, self.visits = 0.0, (0, 0), {}

    def send(self, left, right):
        self.cmd = [clamp(left, -0.15, 0.15), clamp(right, -0.15, 0.15)]
        self.driveMotors(*self.cmd)

    def next_cell(self, heading):
        a = math.radians(heading)
        return (self.cell[0] + round(math.cos(a)), self.cell[1] + round(math.sin(a)))

    def run(self):
        self.readSensors()
        heading = round(self.measures.compass / 90.0) * 90.0
        mode = "decide"
        while True:
            m, ir = self.measures, self.measures.irSensor
            if m.ground == 0:
                self.setVisitingLed(True)
                self.send(0, 0)
                self.finish()
            elif mode == "decide":
                n = self.visits.get(self.cell, 0) + 1
                self.visits[self.cell] = n
                draw.cell(self.cell[0] * CELL, self.cell[1] * CELL, "rgba(40, 170, 90, %.2f)" % min(0.8, 0.25 * n))
                options = [t for t, i in ((90, LEFT), (0, FRONT), (-90, RIGHT)) if ir[i] < OPEN] or [180]
                options.sort(key=lambda t: self.visits.get(self.next_cell(wrap(heading + t)), 0))
                heading = wrap(heading + options[0])
                mode = "turn"
            if mode == "turn":
                err = wrap(heading - m.compass)
                if abs(err) > 3 or abs(self.out[1] - self.out[0]) > 0.02:
                    w = clamp(math.radians(err) * 0.25, -0.08, 0.08)
                    self.send(-w, w)
                else:
                    mode, self.travelled = "drive", 0.0
            if mode == "drive" and m.ground != 0:
                lin = (self.out[0] + self.out[1]) / 2
                wall_ahead = ir[FRONT] > 1.6 and 1 / ir[FRONT] - CENTRE_GAP <= lin
                if self.travelled + lin >= CELL or wall_ahead:
                    old, self.cell = self.cell, self.next_cell(heading)
                    draw.line([(old[0] * CELL, old[1] * CELL), (self.cell[0] * CELL, self.cell[1] * CELL)], "rgba(20, 90, 50, 0.9)")
                    mode = "decide"
                    self.send(0, 0)
                else:
                    rot = math.radians(wrap(heading - m.compass)) * 0.3
                    if ir[LEFT] > OPEN and ir[RIGHT] > OPEN:
                        rot += 0.02 * (ir[RIGHT] - ir[LEFT])
                    self.send(SPEED - rot / 2, SPEED + rot / 2)
            self.readSensors()
            self.out = [(self.cmd[0] + self.out[0]) / 2, (self.cmd[1] + self.out[1]) / 2]
            self.travelled += (self.out[0] + self.out[1]) / 2


if __name__ == "__main__":
    Explorer("explorer", 1, [0.0, 60.0, -60.0, 180.0], "localhost").run()
`;

export const TEMPLATES: Template[] = [
  { id: "js-wall-follower", label: "wall follower", language: "javascript", code: JS_WALL_FOLLOWER },
  { id: "js-explorer", label: "minimal explorer", language: "javascript", code: JS_EXPLORER },
  { id: "py-wall-follower", label: "wall follower", language: "python", code: PY_WALL_FOLLOWER },
  { id: "py-explorer", label: "minimal explorer", language: "python", code: PY_EXPLORER },
];

/** The template a language starts with (its wall follower). */
export function starter(language: Language): Template {
  return TEMPLATES.find((t) => t.language === language)!;
}
