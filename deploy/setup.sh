#!/usr/bin/env bash
# Installs the Debian 12 packages hotbed builds and runs with; installs nothing already present.
# munge and slurm-wlm: the tests start a single-node Slurm cluster for --executor slurm;
# prometheus (promtool) tests the alerting rules; chromium, its driver and selenium test the
# dashboard in a real browser.
set -euo pipefail
packages=(cmake g++ make clang-format git openssl libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
          libeigen3-dev libhdf5-dev libspdlog-dev libgtest-dev libcli11-dev libsqlitecpp-dev
          libbenchmark-dev python3-grpcio python3-protobuf python3-h5py python3-numpy
          python3-matplotlib python3-venv python3-pip
          munge slurm-wlm procps prometheus-cpp-dev
          prometheus chromium chromium-driver python3-selenium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi
