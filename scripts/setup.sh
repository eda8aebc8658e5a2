#!/usr/bin/env bash
# Set-up on a fresh Debian machine: installs what is missing from Debian's
# packages, builds Release into build/, and remeshes the bundled demo mesh
# (data/dr_femur.obj -> out/dr_femur.obj), then verifies the written file.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install_missing.sh cmake g++ make libembree-dev libtbb-dev libeigen3-dev nlohmann-json3-dev \
  catch2 libcli11-dev libxtensor-dev libxsimd-dev pybind11-dev python3-dev python3-numpy

# The Python module and its test want Debian's python3 (it has numpy), not
# whatever python3 comes first on PATH.
python_flag=()
if /usr/bin/python3 -c "import numpy" >/dev/null 2>&1; then python_flag=(-DPython_EXECUTABLE=/usr/bin/python3); fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${python_flag[@]}"
cmake --build build -j"$(nproc)"

mkdir -p out
./build/ninety remesh data/dr_femur.obj -o out/dr_femur.obj --report out/dr_femur.json
./build/ninety check data/dr_femur.obj out/dr_femur.obj
