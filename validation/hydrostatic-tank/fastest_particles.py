"""Where the noise of a still tank is: the smallest pressure and the fastest particles of one
houle snapshot (.vtu, raw appended data as houle writes it).
Usage: /usr/bin/python3 validation/hydrostatic-tank/fastest_particles.py OUT/particles_000005.vtu [N]"""
import re
import sys

import numpy as np

TYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "UInt32": "<u4", "UInt8": "u1",
         "Int64": "<i8"}


def read_vtu(path):
    data = open(path, "rb").read()
    i = data.index(b"<AppendedData")
    start = data.index(b"_", i) + 1
    arrays = {}
    for m in re.finditer(r"<DataArray([^>]*)>", data[:i].decode()):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        offset = start + int(attrs["offset"])
        size = int(np.frombuffer(data[offset:offset + 8], dtype="<u8")[0])
        a = np.frombuffer(data[offset + 8:offset + 8 + size], dtype=TYPES[attrs["type"]])
        n = int(attrs.get("NumberOfComponents", 1))
        arrays[attrs["Name"]] = a.reshape(-1, n) if n > 1 else a
    return arrays


d = read_vtu(sys.argv[1])
n = int(sys.argv[2]) if len(sys.argv) > 2 else 8
speed = np.linalg.norm(d["velocity"], axis=1)
print(f"min pressure {d['pressure'].min():.1f} Pa, max speed {speed.max():.3e} m/s")
for k in np.argsort(-speed)[:n]:
    x = d["Points"][k]
    print(f"  x = {x[0]:.3f} m, z = {x[1]:.3f} m, |u| = {speed[k]:.2e} m/s")
