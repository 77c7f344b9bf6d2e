// Scripted user agents shared by the user-agent tests.

// The `reactive` fixture agent (crates/session/src/reactive.rs), ported to both APIs.
export const JS_REACTIVE = `const CRUISE = 0.12, TURN = 0.1, FRONT_LIMIT = 1.5, SIDE_LIMIT = 2.6;
let turnCycles = 0, turnSign = 1, visited = false;
export function step(m) {
  const front = m.ir[0] ?? 0, left = m.ir[1] ?? 0, right = m.ir[2] ?? 0;
  let l, r;
  if (turnCycles > 0) { turnCycles -= 1; l = -TURN * turnSign; r = TURN * turnSign; }
  else if (front > FRONT_LIMIT || m.collision === true) {
    turnSign = left <= right ? 1 : -1; turnCycles = 4; l = -TURN * turnSign; r = TURN * turnSign;
  }
  else if (left > SIDE_LIMIT && left >= right) { l = CRUISE; r = CRUISE * 0.4; }
  else if (right > SIDE_LIMIT) { l = CRUISE * 0.4; r = CRUISE; }
  else { l = CRUISE; r = CRUISE; }
  const a = { left: l, right: r };
  if (m.ground !== null && m.ground >= 0 && !visited) { visited = true; a.visiting = true; }
  else if (m.leds.visiting) a.visiting = false;
  return a;
}
`;
export const PY_REACTIVE = `from croblink import *
CRUISE, TURN, FRONT_LIMIT, SIDE_LIMIT = 0.12, 0.1, 1.5, 2.6
rob = CRobLinkAngs("reactive", 1, [0.0, 60.0, -60.0, 180.0], "localhost")
turn_cycles, turn_sign, visited = 0, 1.0, False
while True:
    rob.readSensors()
    m = rob.measures
    front, left, right = [m.irSensor[i] if m.irSensorReady[i] else 0.0 for i in range(3)]
    if turn_cycles > 0:
        turn_cycles -= 1
        l, r = -TURN * turn_sign, TURN * turn_sign
    elif front > FRONT_LIMIT or (m.collisionReady and m.collision):
        turn_sign = 1.0 if left <= right else -1.0
        turn_cycles = 4
        l, r = -TURN * turn_sign, TURN * turn_sign
    elif left > SIDE_LIMIT and left >= right:
        l, r = CRUISE, CRUISE * 0.4
    elif right > SIDE_LIMIT:
        l, r = CRUISE * 0.4, CRUISE
    else:
        l, r = CRUISE, CRUISE
    rob.driveMotors(l, r)
    if m.groundReady and m.ground >= 0 and not visited:
        visited = True
        rob.setVisitingLed(True)
    elif m.visitingLed:
        rob.setVisitingLed(False)
`;
