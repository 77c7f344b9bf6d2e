// The Python side of Python user agents: the `croblink` module (the CiberRato course client's
// API: CRobLink / CRobLinkAngs / CMeasures), so a course `mainRob.py` runs unchanged
// (`from croblink import *`). `readSensors()` blocks through Pyodide's `run_sync` (JavaScript
// Promise Integration): it hands the commands of the cycle to the worker and suspends until
// the worker gives it the next cycle's Measures; meanwhile the worker is free (Play, Pause,
// Step, speed, snapshots).
export const CROBLINK_PY = String.raw`
"""RatoLab's croblink: the CiberRato course client API, talking to the simulator in this page."""
import _ratolab_bridge as _bridge
from pyodide.ffi import run_sync, to_js

__all__ = ["CRobLink", "CRobLinkAngs", "CMeasures", "draw"]


class _RatoStop(BaseException):
    """Raised inside readSensors() when the page ends the run (reset, new run)."""


class CMeasures:
    def __init__(self):
        self.compassReady = False
        self.compass = 0.0
        self.irSensorReady = [False] * 4
        self.irSensor = [0.0] * 4
        self.beaconReady = False
        self.beacon = (False, 0.0)
        self.time = 0
        self.groundReady = False
        self.ground = -1
        self.collisionReady = False
        self.collision = False
        self.start = False
        self.stop = False
        self.endLed = False
        self.returningLed = False
        self.visitingLed = False
        self.x = 0.0
        self.y = 0.0
        self.dir = 0.0
        self.gpsReady = False
        self.gpsDirReady = False
        self.hearMessage = ""


def _ok(v):
    return v == v  # NaN: not sent this cycle


class CRobLink:
    def __init__(self, robName="rato", robId=1, host="localhost"):
        self.robName = robName
        self.rob_name = robName
        self.robId = robId
        self.host = host
        self.status = 0
        self.measures = CMeasures()
        self._cmd = [None] * 5

    def readSensors(self):
        left, right, visiting, returning, end = self._cmd
        self._cmd = [None] * 5
        got = _bridge.cycle(left, right, visiting, returning, end)
        if hasattr(got, "then"):  # not this cycle's Measures at once: wait for them
            got = run_sync(got)
        if got is None:
            raise _RatoStop()
        v = got.to_py()
        m = self.measures
        m.time = int(v[0])
        for i in range(4):
            m.irSensorReady[i] = _ok(v[1 + i])
            if m.irSensorReady[i]:
                m.irSensor[i] = v[1 + i]
        m.compassReady = _ok(v[5])
        if m.compassReady:
            m.compass = v[5]
        m.groundReady = _ok(v[6])
        if m.groundReady:
            m.ground = int(v[6])
        m.collisionReady = _ok(v[7])
        if m.collisionReady:
            m.collision = v[7] != 0
        m.gpsReady = _ok(v[8]) and _ok(v[9])
        if m.gpsReady:
            m.x = v[8]
            m.y = v[9]
        m.start = v[10] != 0
        m.stop = v[11] != 0
        m.visitingLed = v[12] != 0
        m.returningLed = v[13] != 0
        m.endLed = v[14] != 0

    def driveMotors(self, lPow, rPow):
        self._cmd[0] = float(lPow)
        self._cmd[1] = float(rPow)

    def setVisitingLed(self, val):
        self._cmd[2] = bool(val)

    def setReturningLed(self, val):
        self._cmd[3] = bool(val)

    def finish(self):
        self._cmd[4] = True


class CRobLinkAngs(CRobLink):
    def __init__(self, robName="rato", robId=1, angles=(0.0, 60.0, -60.0, 180.0), host="localhost"):
        CRobLink.__init__(self, robName, robId, host)
        self.angs = list(angles)


class _Draw:
    """Debug drawing in the agent's own frame (origin at the start, x east, y north)."""

    def cell(self, x, y, color=None):
        _bridge.draw.cell(x, y, color)

    def line(self, points, color=None):
        _bridge.draw.line(to_js([[float(p[0]), float(p[1])] for p in points]), color)

    def text(self, x, y, s, color=None):
        _bridge.draw.text(x, y, str(s), color)

    def clear(self):
        _bridge.draw.clear()


draw = _Draw()
`;
