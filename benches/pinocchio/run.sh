#!/usr/bin/env bash
# Builds and runs bench.cpp against the Pinocchio of .venv (build/venv), compiling the
# algorithm templates inline at -O3 as a C++ user of Pinocchio would.
# Needs g++ and the Eigen headers (PyPI cmeel-eigen, installed into .venv here: the
# pinned requirements do not need it). The compile takes ~3 min and ~1.5 GB.
# Usage: benches/pinocchio/run.sh  (from anywhere; uses FANUC_FMU or target/fmu/FanucAM100iB.fmu,
# building it when missing)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
fmu="${FANUC_FMU:-$root/target/fmu/FanucAM100iB.fmu}"
[[ -f "$fmu" ]] || build/fmu >/dev/null
build/venv
.venv/bin/python -m pip install --disable-pip-version-check -q cmeel-eigen==3.4.1
prefix="$root/.venv/lib/python3.11/site-packages/cmeel.prefix"
out="${CARGO_TARGET_DIR:-$root/target}/pinocchio-bench"
mkdir -p "$out"
unzip -p "$fmu" resources/FanucAM100iB.urdf > "$out/FanucAM100iB.urdf"
.venv/bin/python - "$out" <<'PY'
import sys, xml.etree.ElementTree as ET
import pinocchio as pin
out = sys.argv[1]
text = open(f"{out}/FanucAM100iB.urdf").read()
model = pin.buildModelFromXML(text)
gears = {t.find("joint").get("name"): t.find("actuator") for t in ET.fromstring(text).iter("transmission")}
for i in range(1, 7):
    a = gears[f"joint_{i}"]
    n, jm = float(a.findtext("mechanicalReduction")), float(a.findtext("motorInertia"))
    model.armature[i - 1] = n * n * jm
model.saveToText(f"{out}/model.txt")
PY
if [[ ! -x "$out/bench" || benches/pinocchio/bench.cpp -nt "$out/bench" ]]; then
    g++ -std=c++17 -O3 -DNDEBUG \
        -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
        -I"$prefix/include" -I"$prefix/include/eigen3" benches/pinocchio/bench.cpp -o "$out/bench" \
        -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lpinocchio_default -lboost_serialization
fi
"$out/bench" "$out/model.txt" "Pinocchio $(.venv/bin/python -c 'import pinocchio; print(pinocchio.__version__)')"
