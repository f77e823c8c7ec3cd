#!/usr/bin/env python3
"""Upwash and sidewash along the centerline of an attached store, with and without its pylon
(report 7.1.1, fig 14), from `storesep survey flow --json`.

Either give two survey outputs (--with-json, --without-json), or let the script run storesep:
it writes the centerline points, runs the survey on the configuration and on a copy without
pylons (stores no longer carried on them), and plots both.

  /usr/bin/python3 tools/plot_store_flow.py --storesep build/tools/storesep \
      --config configs/single_sc_unfinned.json --store S1 --mach 0.25 --alpha-deg 6 -o store_flow.png
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FT = 0.3048


def store_line(config, store_name, n):
    """Centerline points (aircraft frame, config units) of the named store from nose to base."""
    store = next(s for s in config["stores"] if s["name"] == store_name)
    shape = config["shapes"][config["store_types"][store["type"]]["shape"]]
    length = sum(seg["length"] for seg in shape["segments"])
    nose = store["nose"]
    return length, [(nose["xi"] - length * i / (n - 1), nose["eta"], nose["zeta"]) for i in range(n)]


def run_survey(storesep, config_path, points_csv, mach, alpha_deg):
    out = subprocess.run([storesep, "survey", "flow", config_path, "--mach", str(mach), "--alpha-deg", str(alpha_deg),
                          "--points", points_csv, "--json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def x_over_l(survey):
    xi = [p["xi_m"] for p in survey["points"]]
    length = xi[0] - xi[-1]
    return [(xi[0] - x) / length for x in xi]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--with-json", help="survey flow --json output with the pylon")
    parser.add_argument("--without-json", help="survey flow --json output without the pylon")
    parser.add_argument("--storesep", help="storesep program (runs the surveys itself)")
    parser.add_argument("--config", help="configuration JSON (with --storesep)")
    parser.add_argument("--store", default="S1", help="store whose centerline is surveyed")
    parser.add_argument("--mach", type=float, default=0.25)
    parser.add_argument("--alpha-deg", type=float, default=6.0)
    parser.add_argument("--points", type=int, default=41)
    parser.add_argument("-o", "--output", default="store_flow.png")
    args = parser.parse_args()

    if args.storesep:
        with open(args.config) as f:
            config = json.load(f)
        unit = "ft" if config.get("units", "SI") == "US" else "m"
        _, points = store_line(config, args.store, args.points)
        with tempfile.TemporaryDirectory() as tmp:
            csv = os.path.join(tmp, "points.csv")
            with open(csv, "w") as f:
                f.write(f"xi_{unit},eta_{unit},zeta_{unit}\n")
                f.writelines(f"{x!r},{y!r},{z!r}\n" for x, y, z in points)
            no_pylon = dict(config)
            no_pylon.pop("pylons", None)
            no_pylon["stores"] = [{k: v for k, v in s.items() if k != "carried_on"} for s in config["stores"]]
            no_pylon_path = os.path.join(tmp, "no_pylon.json")
            with open(no_pylon_path, "w") as f:
                json.dump(no_pylon, f)
            with_pylon = run_survey(args.storesep, args.config, csv, args.mach, args.alpha_deg)
            without_pylon = run_survey(args.storesep, no_pylon_path, csv, args.mach, args.alpha_deg)
    elif args.with_json and args.without_json:
        with open(args.with_json) as f:
            with_pylon = json.load(f)
        with open(args.without_json) as f:
            without_pylon = json.load(f)
    else:
        parser.error("give --storesep and --config, or --with-json and --without-json")

    fig, (ax_w, ax_v) = plt.subplots(2, 1, sharex=True, figsize=(7, 7))
    for survey, label, style in ((with_pylon, "with pylon", "-"), (without_pylon, "without pylon", "--")):
        x = x_over_l(survey)
        ax_w.plot(x, [p["upwash_deg"] for p in survey["points"]], style, label=label)
        ax_v.plot(x, [p["sidewash_deg"] for p in survey["points"]], style, label=label)
    ax_w.axhline(0.0, color="0.6", lw=0.8)
    ax_v.axhline(0.0, color="0.6", lw=0.8)
    ax_w.set_ylabel("upwash angle, deg (+ up)")
    ax_v.set_ylabel("sidewash angle, deg (+ toward +eta)")
    ax_v.set_xlabel("x / l from the store nose")
    ax_w.set_title(f"Attached-store centerline, Mach {with_pylon['mach']:g}, alpha {with_pylon['alpha_deg']:g} deg "
                   f"(store {with_pylon.get('released_store', '')} removed)")
    ax_w.legend()
    ax_v.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    mean = sum(p["upwash_deg"] for p in with_pylon["points"]) / len(with_pylon["points"])
    print(f"{args.output}: mean upwash with pylon {mean:.2f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
