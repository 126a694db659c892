"""Wall traversal, prototyped in Python on the spring plant (plant: spring2d, report section 10.1).

A wallpush.Controller subclass wraps the built-in contact controller: with the brake on it passes
the contact controller's command through; while the brake is released (the friction schedule
the controller plans, RELEASE below) it rolls the vehicle to push the sliding tip sideways to
TARGET and holds contact yaw with the yaw torque (the tip no longer lets roll turn the vehicle);
after the brake is engaged again the tip must stay put. Asserts the tip ends within TOLERANCE of
TARGET and moves less than HOLD after the brake is back on. SI units (m, s, N, N m), angles in rad.

    python3 examples/python/traversal_controller.py OUTDIR     # writes OUTDIR/traversal.csv
"""

import math
import pathlib
import sys

import wallpush

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"
TARGET = 0.3         # m: where the tip goes along the wall
TOLERANCE = 0.01     # m: the tip's final distance from TARGET, at most
HOLD = 0.001         # m: how far the tip may move once the brake is on again
RELEASE = (2.0, 7.0)  # s: the brake is off in [2 s, 7 s): mu_s 0.08, mu_k 0.05 (on: 0.8, 0.6)
R = 0.5              # m: the report vehicle's contact distance r (centre of mass to the tip)


class Traverse(wallpush.Controller):
    """The contact controller, plus a slide mode while the planned brake is released:
    roll setpoint from the tip's lateral error (PD), contact yaw held by the yaw torque."""

    def __init__(self, scenario, kp=1.5, kd=1.0, max_roll=0.03, roll_kp=3.0, roll_kd=0.4, yaw_kp=6.0, yaw_kd=0.8):
        super().__init__()
        self.inner = wallpush.ContactController(scenario)  # its designed gains and rate (50 Hz)
        self.period = self.inner.period
        self.kp, self.kd, self.max_roll = kp, kd, max_roll              # rad/m, rad s/m, rad
        self.roll_kp, self.roll_kd, self.yaw_kp, self.yaw_kd = roll_kp, roll_kd, yaw_kp, yaw_kd  # N m/rad, N m s/rad

    def reset(self):
        self.inner.reset()

    def update(self, t, y, sp):
        c = self.inner.update(t, y, sp)
        if not (RELEASE[0] <= t < RELEASE[1]):
            return c  # brake on: the contact controller unchanged
        tip = y.y + R * math.sin(y.contact_yaw)                       # m, along the wall
        tip_rate = y.vy + R * math.cos(y.contact_yaw) * y.contact_yaw_rate
        roll_sp = -max(-self.max_roll, min(self.max_roll, self.kp * (sp.lateral - tip) - self.kd * tip_rate))
        c.torque_roll = self.roll_kp * (roll_sp - y.roll) - self.roll_kd * y.roll_rate
        tilt = max(math.cos(y.pitch) * math.cos(y.roll), 0.1)
        c.torque_yaw = -(self.yaw_kp * y.contact_yaw + self.yaw_kd * y.contact_yaw_rate) / tilt
        return c


def main(out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    scenario = wallpush.load_scenario(SCENARIOS / "wall-slide-brake.yaml")
    # The Python controller below replaces the scenario's built-in wall-slide controller; the
    # contact controller's keys (rate, gains) stay.
    scenario["controller"] = {"type": "contact", "rate": scenario["controller"]["rate"]}
    on, off = (0.8, 0.6), (0.08, 0.05)
    a, b = RELEASE
    scenario["friction"]["static"] = [[0, on[0]], [a, on[0]], [a, off[0]], [b, off[0]], [b, on[0]]]
    scenario["friction"]["kinetic"] = [[0, on[1]], [a, on[1]], [a, off[1]], [b, off[1]], [b, on[1]]]
    scenario["setpoints"]["lateral"] = [[0, 0], [a, 0], [a + 3, TARGET], [scenario["duration"], TARGET]]

    r = wallpush.run(scenario, controller=Traverse(scenario))
    r.to_pandas().to_csv(out / "traversal.csv", index=False)
    t, tip = r.timeseries["t"], r.timeseries["ee_y"]
    final = tip[-1]
    held = tip[t >= b + 0.5]  # after the brake is on again (0.5 s to settle)
    drift = held.max() - held.min()
    print(f"tip at {final:.4f} m (target {TARGET} m +- {TOLERANCE} m); moved {drift * 1e3:.3f} mm after the brake "
          f"came on (at most {HOLD * 1e3} mm); wrote {out / 'traversal.csv'}")
    assert r.summary["stable"], r.summary
    assert abs(final - TARGET) <= TOLERANCE, final
    assert drift <= HOLD, drift
    assert tip[t < a].max() - tip[t < a].min() <= HOLD  # and did not move before the release


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/traversal")
