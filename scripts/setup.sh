#!/usr/bin/env bash
# Installs every build and test dependency of sistr from Debian packages (Debian 12).
# Idempotent: packages already installed are left as they are. Uses sudo when not root.
set -euo pipefail

packages=(
    build-essential cmake pkg-config python3
    libeigen3-dev libmodbus-dev libgeographiclib-dev libceres-dev
    libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libsqlite3-dev libnanoflann-dev
    # The operator's console's HTTP server (docs/console.md).
    libcpp-httplib-dev
    # OpenCV by component: libopencv-dev would pull in every module (~700 MiB, 193 packages);
    # these three are ~34 MiB (see README, "Dependencies").
    libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
    libgtest-dev libgmock-dev libbenchmark-dev
    # Figures: PLplot's C++ binding with its cairo PNG driver (README, "Dependencies").
    libplplot-dev plplot-driver-cairo
    # Stock Modbus clients the tests drive the gantry emulator with.
    # pymodbus imports serial_asyncio even for TCP; Debian only recommends it.
    mbpoll python3-pymodbus python3-serial-asyncio
    # numpy for the independent truth generator of sistr diagnose (tests/diagnose).
    python3-numpy
    # Headless Chromium (its --headless gives --dump-dom, --screenshot and the DevTools protocol,
    # so chromium-headless-shell is not needed): it renders report.html
    # (tests/cli/cli_html_report_test.cpp) and drives the operator's console page
    # (tests/console/chromium_console_test.py).
    chromium
    # The ASan + UBSan test run and the libFuzzer targets (docs/reliability.md); the format check.
    clang-14 libclang-rt-14-dev clang-format-14
)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#packages[@]} packages already installed"
    exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
