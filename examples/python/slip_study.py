"""Slip study: a sweep of the contact-yaw setpoint against the static friction coefficient on
the spring plant (plant: spring2d, 8 N push, no disturbance), drawn as a matplotlib heat map of
the share of runs whose tip slips, with the analytic slip bound on top: the static bound of
points.csv, friction_margin = mu_s F_normal - sqrt(F_lateral^2 + F_vertical^2) (N) at the
operating point (the rigid model's wall force at the contact-yaw setpoint), zero on the boundary.
Turned by Psi, the vehicle pushes the wall sideways too, so the tip holds only while mu_s is
above about tan(Psi).

Asserts that the boundary lies where the bound says: every point whose margin is clearly
negative (< -MARGIN) slips, every point with a clearly positive margin (> MARGIN) does not (the
points near the bound may go either way: the turn to the setpoint overshoots). Units: N, rad,
s; mu_s dimensionless; probabilities in [0, 1].

    python3 examples/python/slip_study.py OUTDIR     # writes OUTDIR/slip_map.png and points.csv
"""

import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wallpush  # noqa: E402

MARGIN = 0.3  # N: points this far from the bound must slip in every run or in none

SPEC = {
    "name": "slip-study",
    "scenario": {
        "duration": 3.0, "time_step": 0.001, "plant": "spring2d", "vehicle": "report",
        "controller": {"type": "contact", "rate": 50},
        "setpoints": {"force": 8.0, "contact_yaw": 0.0},  # N, rad (the axis below)
        "friction": {"static": 0.8, "kinetic": 0.05},      # kinetic below every mu_s of the axis
        "output": {"rate": 0},
    },
    "seed": 7,
    "seeds": 1,  # no disturbance: one run a point
    "axes": [
        {"key": "setpoints.contact_yaw", "from": 0.0, "to": 0.6, "steps": 13},  # rad
        {"key": "friction.static", "from": 0.1, "to": 0.7, "steps": 13},        # mu_s
    ],
}


def main(out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    result = wallpush.sweep(SPEC)
    points = result["points"]
    points.to_csv(out / "points.csv", index=False)
    yaws = np.sort(points["setpoints.contact_yaw"].unique())
    mus = np.sort(points["friction.static"].unique())
    grid = points.pivot(index="friction.static", columns="setpoints.contact_yaw", values="p_slip").loc[mus, yaws]
    margin = points.pivot(index="friction.static", columns="setpoints.contact_yaw", values="friction_margin").loc[mus, yaws]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    mesh = ax.pcolormesh(yaws, mus, grid.to_numpy(), shading="nearest", cmap="viridis", vmin=0, vmax=1)
    fig.colorbar(mesh, ax=ax, label="share of runs that slip (1)")
    ax.contour(yaws, mus, margin.to_numpy(), levels=[0.0], colors="white", linestyles="--")
    ax.set_xlabel("contact-yaw setpoint (rad)")
    ax.set_ylabel("static friction coefficient mu_s (1)")
    ax.set_title("Slip on the spring plant at 8 N; dashed: the static bound mu_s F_n = |F_t|", fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "slip_map.png", dpi=100)
    plt.close(fig)

    clear_slip = points[points["friction_margin"] < -MARGIN]
    clear_hold = points[points["friction_margin"] > MARGIN]
    print(f"{len(result['runs'])} runs at {len(points)} points; {len(clear_slip)} clearly beyond the bound "
          f"(p_slip {clear_slip['p_slip'].min():.2f}..{clear_slip['p_slip'].max():.2f}), {len(clear_hold)} clearly "
          f"within (p_slip {clear_hold['p_slip'].min():.2f}..{clear_hold['p_slip'].max():.2f}); wrote {out / 'slip_map.png'}")
    assert (out / "slip_map.png").stat().st_size > 1000
    assert len(clear_slip) >= 20 and len(clear_hold) >= 20  # the bound crosses the map
    assert (clear_slip["p_slip"] == 1).all(), clear_slip[["setpoints.contact_yaw", "friction.static", "p_slip"]]
    assert (clear_hold["p_slip"] == 0).all(), clear_hold[["setpoints.contact_yaw", "friction.static", "p_slip"]]


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/slip-study")
