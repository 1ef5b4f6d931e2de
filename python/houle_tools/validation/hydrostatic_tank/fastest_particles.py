"""Where the noise of a still tank is: the smallest pressure and the fastest particles of one
houle snapshot (.vtu, read by houle_tools.vtu_reader).
Usage: PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.hydrostatic_tank.fastest_particles \
OUT/particles_000005.vtu [N]"""
import sys

import numpy as np

from houle_tools.vtu_reader import read_vtu


def main():
    d = read_vtu(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 8
    speed = np.linalg.norm(d["velocity"], axis=1)
    print(f"min pressure {d['pressure'].min():.1f} Pa, max speed {speed.max():.3e} m/s")
    for k in np.argsort(-speed)[:n]:
        x = d["Points"][k]
        print(f"  x = {x[0]:.3f} m, z = {x[1]:.3f} m, |u| = {speed[k]:.2e} m/s")


if __name__ == "__main__":
    main()
