"""Identification round trip: make a lab log of a vehicle whose inertias the fit is not told,
fit it, and run the scenario again with the fitted vehicle.

The truth is the report's quadrotor with inertias other than the section 3 formulas give
(TRUTH, kg m^2); the log comes from the rigid plant with the shipped identification excitation
(scenarios/identification-rigid.yaml, 1 kHz, 10 dBW disturbance), written by wallpush.run's
lab_log like `wallpush run --lab-log`. The fit (wallpush.fit, as `wallpush fit`) starts from the
report's formula inertias, knows only the mass and the contact distance, and fits the report's
model (eqs. 8, 15, 18) with discretisation="euler", the simulator's default integrator (the default,
zoh, is a real vehicle's). Asserts every fitted inertia within TOLERANCE of the truth and that the
fitted vehicle file runs the scenario as the truth does: stable, its contact yaw within a third of
the starting vehicle's distance (rms, rad) from the truth's.

    python3 examples/python/identification_round_trip.py OUTDIR   # log.csv, fit.json, identified.yaml
"""

import json
import pathlib
import sys

import numpy as np

import wallpush

SCENARIO = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "identification-rigid.yaml"
DURATION = 120.0  # s of the excitation logged (all of it: the roll and pitch std is then about 3 %)
TOLERANCE = 0.05  # relative: each fitted inertia within 5 % of the truth
# kg m^2: 15 % to 25 % off the report's formulas (roll and pitch 0.028056, contact yaw 0.40611,
# contact pitch 0.37806), so a fit that stayed at its start would fail.
TRUTH = {"roll": 0.034, "pitch": 0.032, "yaw": 0.060, "contact_yaw": 0.47, "contact_pitch": 0.45}
PARAMETERS = {"roll": "inertia_roll", "pitch": "inertia_pitch", "contact_yaw": "inertia_contact_yaw",
              "contact_pitch": "inertia_contact_pitch"}


def main(out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    truth = {"vehicle": {"name": "truth", "inertia": dict(TRUTH)}}
    scenario = wallpush.load_scenario(SCENARIO, sets={"duration": DURATION})
    scenario.update(truth)
    made = wallpush.run(scenario, lab_log=out / "log.csv")
    assert made.summary["stable"], made.summary

    fitted = wallpush.fit(out / "log.csv", discretisation="euler", write_vehicle=out / "identified.yaml")
    (out / "fit.json").write_text(json.dumps(fitted, indent=2))
    worst = 0.0
    for key, name in PARAMETERS.items():
        p = fitted["parameters"][name]
        error = p["value"] / TRUTH[key] - 1
        worst = max(worst, abs(error))
        print(f"{name}: {p['value']:.5f} +- {p['std']:.5f} {p['unit']} (truth {TRUTH[key]}, {100 * error:+.2f} %)")
        assert p["identifiable"] and abs(error) <= TOLERANCE, (name, p, TRUTH[key])
    assert fitted["converged"]

    # Identify -> simulate: the written vehicle file drives the same scenario, and its contact-yaw
    # response follows the truth's much more closely than the fit's starting vehicle's does.
    def contact_yaw(vehicle):
        sets = {"duration": 10.0} if vehicle is None else {"duration": 10.0, "vehicle": vehicle}
        scenario = wallpush.load_scenario(SCENARIO, sets=sets)
        if vehicle is None:
            scenario.update(truth)
        r = wallpush.run(scenario, output_rate=100)
        assert r.summary["stable"], r.summary
        return r.timeseries["contact_yaw"]

    def rms(a, b):
        return float(np.sqrt(np.mean((a - b) ** 2)))

    reference = contact_yaw(None)
    fitted_error = rms(contact_yaw(str(out / "identified.yaml")), reference)  # rad
    start_error = rms(contact_yaw("report"), reference)
    print(f"worst inertia error {100 * worst:.2f} % (at most {100 * TOLERANCE} %); contact yaw with the fitted "
          f"vehicle {1e3 * fitted_error:.3f} mrad rms from the truth's (starting vehicle: {1e3 * start_error:.3f} mrad); "
          f"wrote {out / 'fit.json'} and {out / 'identified.yaml'}")
    assert fitted_error < start_error / 3, (fitted_error, start_error)

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/identification")
