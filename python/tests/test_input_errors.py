"""InputError: a bad scenario raises wallpush.InputError with the program's exit-2 line as its
message and the same file, line and key; a dict scenario with the same problem names the same
key and problem."""

import pytest

import wallpush
from conftest import run_cli

BASE = """duration: 1.0
plant: rigid
vehicle: report
controller:
  type: contact
  rate: 50
setpoints:
  force: 7.27
output:
  rate: 100
"""

# (what, the scenario text, the same scenario as a dict, the key named)
CASES = [
    ("unknown key", BASE + "durration: 2\n", {"durration": 2}, "durration"),
    ("unknown nested key", BASE.replace("  rate: 50\n", "  rat: 50\n"), {"controller": {"type": "contact", "rat": 50}},
     "controller.rat"),
    ("wrong type", BASE.replace("duration: 1.0", "duration: [1, 2]"), {"duration": [1, 2]}, "duration"),
    ("wrong type (text)", BASE.replace("duration: 1.0", "duration: long"), {"duration": "long"}, "duration"),
    ("bad value", BASE.replace("duration: 1.0", "duration: -1"), {"duration": -1}, "duration"),
    ("unknown plant", BASE.replace("plant: rigid", "plant: wobbly"), {"plant": "wobbly"}, "plant"),
    ("another plant's key", BASE + "spring:\n  stiffness: 1.0e5\n", {"spring": {"stiffness": 1.0e5}}, "spring"),
]


@pytest.mark.parametrize("what, text, as_dict, key", CASES, ids=[c[0] for c in CASES])
def test_input_error_says_what_the_program_says(wallpush_exe, tmp_path, what, text, as_dict, key):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = run_cli(wallpush_exe, "run", path, "-o", tmp_path / "out", "--no-plots", "-q")
    assert out.returncode == 2, out.stderr
    for call in (lambda: wallpush.load_scenario(path), lambda: wallpush.run(path)):
        with pytest.raises(wallpush.InputError) as e:
            call()
        assert out.stderr == f"wallpush: error: {e.value}\n"
        assert e.value.file == str(path)
        assert e.value.key == key
        assert e.value.line > 0 and f"{path}:{e.value.line}: key '{key}'" in out.stderr
        assert isinstance(e.value, ValueError)
    file_error = e.value

    with pytest.raises(wallpush.InputError) as d:
        wallpush.load_scenario(as_dict)
    assert (d.value.file, d.value.line, d.value.key) == ("", 0, key)
    assert d.value.problem == file_error.problem
    assert str(d.value) == f"key '{key}': {file_error.problem}"


@pytest.mark.parametrize("bad_set, key", [("controller.rate=-5", "controller.rate"), ("controller.rte=3", "controller.rte"),
                                          ("duration", "duration")])
def test_a_bad_set_is_an_input_error(wallpush_exe, tmp_path, bad_set, key):
    path = tmp_path / "ok.yaml"
    path.write_text(BASE)
    out = run_cli(wallpush_exe, "run", path, "-o", tmp_path / "out", "--no-plots", "-q", "--set", bad_set)
    assert out.returncode == 2
    with pytest.raises(wallpush.InputError) as e:
        wallpush.run(path, sets=[bad_set])
    assert out.stderr == f"wallpush: error: {e.value}\n"
    assert e.value.key == key


def test_a_missing_file_and_an_unconvertible_value(wallpush_exe, tmp_path):
    missing = tmp_path / "missing.yaml"
    out = run_cli(wallpush_exe, "run", missing, "-o", tmp_path / "out", "-q")
    with pytest.raises(wallpush.InputError) as e:
        wallpush.load_scenario(missing)
    assert out.returncode == 2 and out.stderr == f"wallpush: error: {e.value}\n"
    with pytest.raises(wallpush.InputError) as e:
        wallpush.load_scenario({"setpoints": {"force": object()}})
    assert e.value.key == "setpoints.force"


# The scenario cases of the program's own suite (tests/cli/test_errors.cpp), each a file.
CLI_SUITE = [
    ("yaml syntax", "duration: 1\nsetpoints:\n  force: [1, 2\n"),
    ("unknown key", "duration: 1\ncontroller:\n  type: contact\n  rte: 50\n"),
    ("not a number", "duration: fast\n"),
    ("not a boolean", "saturation: maybe\n"),
    ("negative mass", "vehicle:\n  mass: -1.4\n"),
    ("period not a multiple", "time_step: 0.003\ncontroller:\n  rate: 50\n"),
    ("nan", "setpoints:\n  force: .nan\n"),
    ("unknown plant", "plant: soft\n"),
    ("spring block on rigid", "spring:\n  stiffness: 1000\n"),
    ("contact-rate key on baseline", "controller:\n  type: baseline\n  rate: 50\n  inner_rate: 500\n"),
    ("contact gains on baseline", "controller:\n  type: baseline\n  gains:\n    pitch_kp: 3\n"),
    ("unknown design model", "controller:\n  lqr:\n    model: exact\n"),
    ("unknown controller", "controller:\n  type: pid\n"),
    ("empty file", ""),
    ("not a map", "- 1\n- 2\n"),
]


def test_a_file_without_a_final_line_break_runs_in_both(wallpush_exe, tmp_path):
    # YAML without its last line break is read, by the program and the package.
    path = tmp_path / "s.yaml"
    path.write_text("duration: 0.1\noutput:\n  rate: 0")
    out = run_cli(wallpush_exe, "run", path, "-o", tmp_path / "out", "--no-plots", "-q")
    assert out.returncode == 0, out.stderr
    assert wallpush.run(path).summary["steps"] == 100


@pytest.mark.parametrize("what, text", CLI_SUITE, ids=[c[0] for c in CLI_SUITE])
def test_the_programs_suite_cases(wallpush_exe, tmp_path, what, text):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    out = run_cli(wallpush_exe, "run", path, "-o", tmp_path / "out", "--no-plots", "-q")
    assert out.returncode == 2, out.stderr
    with pytest.raises(wallpush.InputError) as e:
        wallpush.run(path)
    assert out.stderr == f"wallpush: error: {e.value}\n"
    assert e.value.file == str(path)
    assert str(e.value).startswith(f"{path}:{e.value.line}: " if e.value.line > 0 else f"{path}: ")
    assert e.value.key == "" or f"key '{e.value.key}': " in str(e.value)
