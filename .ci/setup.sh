#!/usr/bin/env bash
# .ci/setup.sh: README set-up command 1. On a fresh Debian 12 machine: installs the Debian
# packages of .ci/packages.txt, builds wallpush (Release, into build/), makes the Python package
# importable by /usr/bin/python3 and runs the headline scenario report-force-ramp, writing its
# outputs and plots to out/report-force-ramp/.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
mapfile -t pkgs < <(grep -v '^#' .ci/packages.txt | grep -v '^$')
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${pkgs[@]}" > /dev/null
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
rm -f build-configure.log
cmake --build build -j"$(nproc)"
# The Python package (python/README.md): a .pth file in the Debian interpreter's site directory
# names build/python, so /usr/bin/python3 imports the package this build made (and each rebuild).
if [ -f build/python/wallpush/__init__.py ]; then
  site="$(/usr/bin/python3 -c 'import sysconfig; print(sysconfig.get_path("platlib"))')"
  $SUDO mkdir -p "$site"
  echo "$PWD/build/python" | $SUDO tee "$site/wallpush.pth" > /dev/null
fi
./build/app/wallpush run scenarios/report-force-ramp.yaml -o out/report-force-ramp
