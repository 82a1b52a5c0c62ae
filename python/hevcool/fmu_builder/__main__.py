"""``python -m hevcool.fmu_builder [NAME ...] [--tool pymoca|omc] [--omc-driver script|ompython] [--out DIR] [--force]``"""

from __future__ import annotations

import argparse
import sys
import time

from . import FMUS, build_fmu


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m hevcool.fmu_builder", description=__doc__)
    parser.add_argument("names", nargs="*", help=f"FMUs to build (default: all of {', '.join(FMUS)})")
    parser.add_argument("--tool", choices=("pymoca", "omc"), default="pymoca")
    parser.add_argument("--omc-driver", choices=("script", "ompython"), default="script",
                        help="with --tool omc: a .mos script per FMU (works as root) or an OMPython session")
    parser.add_argument("--out", default=None, help="output folder (default: fmus/, with --tool omc fmus/omc/)")
    parser.add_argument("--force", action="store_true", help="rebuild even if up to date")
    args = parser.parse_args(argv)
    for name in args.names or FMUS:
        t0 = time.perf_counter()
        try:
            path, rebuilt = build_fmu(name, out_dir=args.out, tool=args.tool, force=args.force,
                                     omc_driver=args.omc_driver)
        except Exception as exc:  # report which FMU failed, then stop
            print(f"error: building {name} failed: {exc}", file=sys.stderr)
            return 1
        state = f"built in {time.perf_counter() - t0:.1f} s" if rebuilt else "up to date"
        print(f"{path}: {state}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
