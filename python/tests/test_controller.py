"""wallpush.Controller: controllers written in Python run through the same loop, mixer and
saturation as the built-in ones; exceptions inside update end the run and are re-raised."""

import math
import traceback

import numpy as np
import pytest

import wallpush
from conftest import SCENARIOS


class PythonContact(wallpush.Controller):
    """The report's contact controller (torque form, fig. 9) re-implemented in Python from the
    built-in one's gains: eqs. 11, 19, 27 and the altitude PD with its feed-forward.

    Written as fast Python: the gains are plain floats unpacked from one tuple (a NumPy scalar
    costs about 0.1 us an operation, a float's 0.02 us), every field of y and sp is read once,
    the functions are bound as default arguments (no global look-up) and the command is returned
    as a tuple (thrust, torque_roll, torque_pitch, torque_yaw). The whole law runs every update."""

    def __init__(self, builtin):
        super().__init__()
        self.period = builtin.period
        g = builtin.gains
        K, N = g["K"].tolist(), g["N"].tolist()
        # (K row 0, K row 1, N row sums, pitch PD, altitude PD, m g): N s (rad), N m s (rad), N.
        self.gains = (*K[0], *K[1], N[0][0] + N[0][1], N[1][0] + N[1][1], g["pitch_kp"], g["pitch_kd"],
                      g["altitude_kp"], g["altitude_kd"], builtin.model_weight)
        self.builtin = builtin

    def update(self, t, y, sp, cos=math.cos, atan=math.atan):
        k00, k01, k02, k03, k10, k11, k12, k13, n0, n1, kp, kd, kpz, kdz, weight = self.gains
        psi, psi_rate, roll, roll_rate, pitch = y.contact_yaw, y.contact_yaw_rate, y.roll, y.roll_rate, y.pitch
        yaw_sp = sp.contact_yaw
        tilt = cos(pitch) * cos(roll)
        if tilt < 0.1:
            tilt = 0.1
        thrust = (weight + kpz * (sp.altitude - y.z) - kdz * y.vz) / tilt
        torque_roll = n0 * yaw_sp - (k00 * psi + k01 * psi_rate + k02 * roll + k03 * roll_rate)  # eq. 27
        torque_yaw = n1 * yaw_sp - (k10 * psi + k11 * psi_rate + k12 * roll + k13 * roll_rate)
        torque_pitch = kp * (atan(sp.force / weight) - pitch) - kd * y.pitch_rate  # eq. 11: the pitch setpoint
        return (thrust, torque_roll, torque_pitch, torque_yaw)


class Wrapping(wallpush.Controller):
    """A Python controller that holds a built-in one and passes its commands on."""

    def __init__(self, inner):
        super().__init__()
        self.inner = inner
        self.period = inner.period
        self.updates = 0

    def update(self, t, y, sp):
        self.updates += 1
        return self.inner.update(t, y, sp)


PLANTS = [
    ("report-contact-pitch.yaml", ["duration=4"]),  # rigid, disturbance, contact pitch moving
    ("spring-step-response.yaml", ["duration=3"]),  # spring2d
]


@pytest.mark.parametrize("scenario, sets", PLANTS, ids=["rigid", "spring2d"])
def test_python_contact_controller_gives_the_builtin_series(scenario, sets):
    path = SCENARIOS / scenario
    builtin = wallpush.run(path, sets=sets)
    mine = wallpush.run(path, sets=sets, controller=PythonContact(wallpush.ContactController(path, sets)))
    assert builtin.summary["stable"] and mine.summary["stable"]
    assert builtin.summary["controller"] == "contact" and mine.summary["controller"] == "PythonContact"
    assert list(mine.timeseries) == list(builtin.timeseries)
    for name, column in builtin.timeseries.items():
        np.testing.assert_allclose(mine.timeseries[name], column, rtol=0, atol=1e-12, err_msg=name)
    # The run moved: a comparison of constants would prove nothing.
    assert np.ptp(builtin.timeseries["torque_roll"]) > 1e-3


@pytest.mark.parametrize("scenario, sets", PLANTS, ids=["rigid", "spring2d"])
def test_a_wrapped_builtin_is_the_builtin_to_the_bit(scenario, sets):
    path = SCENARIOS / scenario
    builtin = wallpush.run(path, sets=sets)
    w = Wrapping(wallpush.ContactController(path, sets))
    wrapped = wallpush.run(path, sets=sets, controller=w)
    for name, column in builtin.timeseries.items():
        np.testing.assert_array_equal(wrapped.timeseries[name], column, err_msg=name)
    assert w.updates == 50 * float(sets[0].split("=")[1]) + 1  # 50 Hz, and the final row's update
    assert wrapped.summary["max_abs_contact_yaw"] == builtin.summary["max_abs_contact_yaw"]


@pytest.mark.parametrize(
    "scenario, sets, kind",
    [
        ("report-step-response.yaml", ["duration=4"], "baseline"),  # report-contact-pitch sets contact gains
        ("spring-step-response.yaml", ["duration=3"], "baseline"),
        ("report-contact-pitch.yaml", ["duration=4"], "contact-rate"),
        ("spring-step-response.yaml", ["duration=3"], "contact-rate"),
    ],
    ids=["baseline-rigid", "baseline-spring2d", "contact-rate-rigid", "contact-rate-spring2d"],
)
def test_every_builtin_controller_can_be_held_and_wrapped(scenario, sets, kind):
    # builtin_controller gives the scenario's controller of any registered type; wrapped in a
    # Python controller it gives the built-in run to the bit, on every plant.
    path = SCENARIOS / scenario
    sets = sets + [f"controller.type={kind}"]
    builtin = wallpush.run(path, sets=sets)
    inner = wallpush.builtin_controller(path, sets)
    assert isinstance(inner, wallpush.Controller) and inner.name == builtin.summary["controller"] == kind
    assert isinstance(inner, wallpush.ContactController) == (kind == "contact-rate")
    wrapped = wallpush.run(path, sets=sets, controller=Wrapping(inner))
    for name, column in builtin.timeseries.items():
        np.testing.assert_array_equal(wrapped.timeseries[name], column, err_msg=name)
    assert np.ptp(builtin.timeseries["torque_roll"]) > 0  # the controller acted


def test_builtin_controller_refuses_an_unknown_type_as_the_program_does():
    with pytest.raises(wallpush.InputError) as e:
        wallpush.builtin_controller(SCENARIOS / "report-step-response.yaml", ["controller.type=nope"])
    assert e.value.key == "controller.type" and "baseline" in str(e.value)


def test_the_python_controller_goes_through_the_mixer_and_saturation():
    class FullThrust(wallpush.Controller):
        period = 0.02

        def update(self, t, y, sp):
            return wallpush.Command(thrust=1000.0)  # far beyond 4 x 8.5 N

    sets = ["duration=0.2", "saturation=true"]
    r = wallpush.run(SCENARIOS / "report-step-response.yaml", controller=FullThrust(), sets=sets)
    assert r.summary["saturation_fraction"] == 1.0
    assert r.timeseries["thrust"][0] == pytest.approx(4 * 8.5, abs=1e-9)  # what the motors deliver
    assert np.all(r.timeseries["saturated"] == 1.0)


def test_an_exception_in_update_ends_the_run_and_is_reraised():
    path = SCENARIOS / "report-step-response.yaml"

    class Failing(wallpush.Controller):
        def __init__(self):
            super().__init__()
            self.inner = wallpush.ContactController(path)
            self.period = 0.02
            self.calls = 0

        def update(self, t, y, sp):
            self.calls += 1
            if t >= 0.5:
                raise ZeroDivisionError("no more commands")
            return self.inner.update(t, y, sp)

    c = Failing()
    with pytest.raises(ZeroDivisionError, match="no more commands") as e:
        wallpush.run(path, controller=c)
    assert c.calls == 26  # t = 0, 0.02, ..., 0.5: the run ended at the first failing update
    frames = traceback.extract_tb(e.value.__traceback__)
    assert frames[-1].name == "update" and frames[-1].filename == __file__
    failure = e.value.wallpush_summary["failure"]
    assert failure == {"quantity": "exception: ZeroDivisionError: no more commands", "time": 0.5,
                       "source": "controller Failing"}
    assert e.value.wallpush_summary["stable"] is False


def test_bad_controllers_are_refused():
    class NoPeriod(wallpush.Controller):
        def update(self, t, y, sp):
            return wallpush.Command()

    with pytest.raises(TypeError, match="period"):
        wallpush.run(SCENARIOS / "report-step-response.yaml", controller=NoPeriod(), sets=["duration=0.1"])

    class WrongReturn(wallpush.Controller):
        period = 0.02

        def update(self, t, y, sp):
            return [1.0, 0.0, 0.0, 0.0]  # a list: only a Command or a tuple of four

    with pytest.raises(TypeError, match="wallpush.Command or a tuple .* not list"):
        wallpush.run(SCENARIOS / "report-step-response.yaml", controller=WrongReturn(), sets=["duration=0.1"])

    class ShortTuple(wallpush.Controller):
        period = 0.02

        def update(self, t, y, sp):
            return (1.0, 0.0, 0.0)

    with pytest.raises(TypeError, match="not a tuple of 3"):
        wallpush.run(SCENARIOS / "report-step-response.yaml", controller=ShortTuple(), sets=["duration=0.1"])

    class TextInTuple(wallpush.Controller):
        period = 0.02

        def update(self, t, y, sp):
            return (1.0, "0", 0.0, 0.0)

    with pytest.raises(TypeError, match="not a tuple holding '0'"):
        wallpush.run(SCENARIOS / "report-step-response.yaml", controller=TextInTuple(), sets=["duration=0.1"])

    class OddPeriod(wallpush.Controller):
        period = 0.0105  # not a whole multiple of the 1 ms step

        def update(self, t, y, sp):
            return wallpush.Command()

    with pytest.raises(ValueError, match="whole multiple"):
        wallpush.run(SCENARIOS / "report-step-response.yaml", controller=OddPeriod(), sets=["duration=0.1"])


# Run in a child interpreter: a crash there is a failed test here, not a dead test run.
_BEFORE_INIT = """
import wallpush
class {name}(wallpush.{base}):
    def __init__(self):
        {line}
        {init}
    def update(self, t, y, sp):
        return wallpush.Command()
try:
    {name}()
except TypeError as e:
    print("TypeError:", e)
"""


@pytest.mark.parametrize(
    "base, line, init",
    [
        ("Controller", "self.period = 0.02", "super().__init__()"),
        ("Controller", "self.period = 0.02", "pass"),
        ("Controller", "self.reset()", "super().__init__()"),
        ("Controller", "print(self.name)", "pass"),
        ("Controller", "wallpush.Controller.update(self, 0.0, wallpush.Measurement(), wallpush.Setpoints())", "pass"),
        ("ContactController", "print(self.gains)", "super().__init__()"),
        ("ContactController", "print(self.pitch_setpoint(10.0))", "pass"),
    ],
)
def test_using_the_object_before_the_base_init_is_a_type_error_not_a_crash(base, line, init):
    import subprocess
    import sys

    code = _BEFORE_INIT.format(name="Mine", base=base, line=line, init=init)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "TypeError:" in r.stdout and "super().__init__() first" in r.stdout, r.stdout + r.stderr


def test_measurement_and_setpoints_fields():
    seen = {}

    class Recorder(wallpush.Controller):
        period = 0.02

        def update(self, t, y, sp):
            if not seen:
                seen.update(t=t, y={f: getattr(y, f) for f in MEASUREMENT}, sp={f: getattr(sp, f) for f in SETPOINTS})
            return wallpush.Command(thrust=13.7)

    MEASUREMENT = ["contact_yaw", "contact_yaw_rate", "contact_pitch", "contact_pitch_rate", "roll", "roll_rate",
                   "pitch", "pitch_rate", "yaw", "yaw_rate", "x", "y", "z", "vx", "vy", "vz"]
    SETPOINTS = ["force", "contact_yaw", "altitude", "lateral"]
    wallpush.run(SCENARIOS / "report-contact-pitch.yaml", controller=Recorder(), sets=["duration=0.1"])
    assert seen["t"] == 0.0
    assert seen["y"]["contact_pitch"] == pytest.approx(0.1, abs=1e-12)  # the scenario's initial state
    assert seen["sp"]["force"] == pytest.approx(7.27, abs=1e-12)


def test_the_contact_controller_is_the_scenarios():
    path = SCENARIOS / "report-step-response.yaml"
    c = wallpush.ContactController(path)
    design = wallpush.run(path, sets=["duration=0.1"]).summary["design"]
    np.testing.assert_array_equal(c.gains["K"], np.array(design["K"]))
    np.testing.assert_array_equal(c.gains["N"], np.array(design["N"]))
    assert c.period == 0.02 and c.name == "contact"
    assert c.model_weight == pytest.approx(1.4 * 9.81, rel=1e-15)  # the report's vehicle, m g
    assert c.pitch_setpoint(7.27) == pytest.approx(0.487, abs=5e-4)  # eq. 11
    assert wallpush.ContactController(rate=25).period == pytest.approx(0.04, rel=1e-15)
    heavier = wallpush.ContactController(vehicle={"mass": 1.6})
    assert heavier.model_weight == pytest.approx(1.6 * 9.81, rel=1e-15)
    with pytest.raises(wallpush.InputError) as e:
        wallpush.ContactController(path, ["controller.type=baseline"])
    assert e.value.key == "controller.type"
    with pytest.raises(AttributeError):
        c.period = 0.01  # a built-in controller's period is its scenario's


class PythonContactCommand(PythonContact):
    """PythonContact returning its command as a wallpush.Command (by keywords)."""

    def update(self, t, y, sp):
        thrust, roll, pitch, yaw = super().update(t, y, sp)
        return wallpush.Command(thrust=thrust, torque_roll=roll, torque_pitch=pitch, torque_yaw=yaw)


def test_a_tuple_is_the_same_command():
    path = SCENARIOS / "report-contact-pitch.yaml"
    sets = ["duration=4"]
    mine = wallpush.run(path, sets=sets, controller=PythonContactCommand(wallpush.ContactController(path, sets)))
    tupled = wallpush.run(path, sets=sets, controller=PythonContact(wallpush.ContactController(path, sets)))
    for name, column in mine.timeseries.items():
        np.testing.assert_array_equal(tupled.timeseries[name], column, err_msg=name)
    assert np.ptp(mine.timeseries["torque_roll"]) > 1e-3


def test_a_kept_measurement_keeps_its_values():
    # y and sp are refilled for the next update only when the update did not keep them.
    class Keeper(wallpush.Controller):
        period = 0.02

        def __init__(self, inner):
            super().__init__()
            self.inner = inner
            self.kept, self.seen = [], []

        def update(self, t, y, sp):
            if len(self.kept) < 100 and int(round(t / 0.02)) % 2 == 0:  # every other one: the rest are refilled
                self.kept.append((y, sp))
                self.seen.append((y.contact_yaw, y.roll_rate, y.z, sp.contact_yaw))
            return self.inner.update(t, y, sp)

    path = SCENARIOS / "report-step-response.yaml"
    k = Keeper(wallpush.ContactController(path))
    wallpush.run(path, controller=k, sets=["duration=4"])
    assert len(k.kept) == 100
    assert [(y.contact_yaw, y.roll_rate, y.z, sp.contact_yaw) for y, sp in k.kept] == k.seen
    assert len({s[0] for s in k.seen}) > 40 and len({s[3] for s in k.seen}) == 2  # they moved: 0, then 0.2 rad


def test_a_run_does_not_keep_its_controller():
    import gc
    import weakref

    c = Wrapping(wallpush.ContactController(SCENARIOS / "report-step-response.yaml"))
    wallpush.run(SCENARIOS / "report-step-response.yaml", controller=c, sets=["duration=0.1"])
    assert c.updates == 6
    ref = weakref.ref(c)
    del c
    gc.collect()
    assert ref() is None


def test_fields_read_and_write():
    y = wallpush.Measurement()
    y.vz, y.pitch = 2, 0.25  # an int is a number
    assert (y.vz, y.pitch, y.roll) == (2.0, 0.25, 0.0) and type(y.vz) is float
    with pytest.raises(TypeError):
        y.roll = "0.1"
    with pytest.raises(AttributeError):
        del y.roll
    c = wallpush.Command(thrust=13.7, torque_yaw=-0.5)
    c.torque_roll = 0.125
    assert (c.thrust, c.torque_roll, c.torque_pitch, c.torque_yaw) == (13.7, 0.125, 0.0, -0.5)
    assert "Psi, rad" in wallpush.Measurement.contact_yaw.__doc__
