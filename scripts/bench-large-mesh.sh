#!/usr/bin/env bash
# Times loading a problem whose world is one large binary STL: a closed
# UV sphere of about TRIANGLES triangles (default 1,000,000: 50 MB), written
# to /tmp, loaded with `qmp levels` under /usr/bin/time -v (wall time and
# peak RSS). A measurement, not a test.
#
#   scripts/bench-large-mesh.sh [QMP_BINARY] [TRIANGLES]
#
# QMP_BINARY defaults to build/qmp. Needs Debian's python3-numpy.
set -euo pipefail
cd "$(dirname "$0")/.."
qmp=${1:-build/qmp}
triangles=${2:-1000000}
dir=$(mktemp -d /tmp/qmp-large-mesh.XXXXXX)
trap 'rm -rf "$dir"' EXIT

/usr/bin/python3 - "$dir/sphere.stl" "$triangles" <<'PY'
import sys
import numpy as np

path, wanted = sys.argv[1], int(sys.argv[2])
# A UV sphere of radius 1 with `rings` x `segments` quads, two triangles each
# (the pole rows are degenerate slivers, which the loader keeps).
segments = max(3, int(round((wanted / 2) ** 0.5 * 2 ** 0.5)))
rings = max(2, wanted // (2 * segments))
theta = np.linspace(0.0, np.pi, rings + 1)
phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)
t, p = np.meshgrid(theta, phi, indexing="ij")
v = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1)
a, b = v[:-1, :-1], v[1:, :-1]
c, d = v[1:, 1:], v[:-1, 1:]
tri = np.concatenate([np.stack([a, b, c], axis=2).reshape(-1, 3, 3),
                      np.stack([a, c, d], axis=2).reshape(-1, 3, 3)])
n = len(tri)
record = np.zeros(n, dtype=[("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
record["v"] = tri.astype(np.float32)
with open(path, "wb") as f:
    f.write(b"qmp large-mesh benchmark".ljust(80, b" "))
    f.write(np.uint32(n).tobytes())
    f.write(record.tobytes())
print(f"wrote {path}: {n} triangles, {80 + 4 + 50 * n} bytes")
PY

cat > "$dir/large.yaml" <<YAML
robot: {urdf: $PWD/examples/double_l.urdf, base: floating}
world:
  - {name: sphere, mesh: $dir/sphere.stl, pose: {xyz: [0, 0, 0]}}
start: {base: {xyz: [3, 0, 0]}}
goal: {base: {xyz: [-3, 0, 0]}}
YAML

/usr/bin/time -v "$qmp" levels "$dir/large.yaml" >"$dir/out.txt" 2>"$dir/time.txt" || {
  status=$?
  cat "$dir/out.txt" "$dir/time.txt" >&2
  exit "$status"
}
grep -E "Elapsed \(wall|Maximum resident|User time|System time" "$dir/time.txt"
