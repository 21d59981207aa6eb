#!/bin/bash
# Builds deploy/Dockerfile with podman and checks the image the way an operator runs it: a data
# volume and a tokens file, a job submitted from the host's CLI, the container stopped with
# SIGTERM mid-run and started again on the same volume, the job resumed to SUCCEEDED.
# No image registry is needed: the debian:12 base is made with mmdebstrap from Debian's
# packages. Run as root from the repository root, with the host's build in BUILD (for the CLI):
#
#   deploy/container_check.sh [BUILD] [--no-build]   (docs/operations.md has a measured run)
#
# --no-build checks the hotbed-server image already built instead of building it again.
#
# podman runs here with the cgroupfs manager, runc and no default ulimits
# (/etc/containers/containers.conf), on the host's network.
set -euo pipefail
build=${1:-build}
rebuild=true
[ "${2:-}" = "--no-build" ] && rebuild=false
cli=$(realpath "$build/client/hotbed")
work=$(mktemp -d)
trap 'podman rm -f hotbed-check >/dev/null 2>&1 || true; podman volume rm -f hotbed-check-data >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
for p in podman runc mmdebstrap; do
  command -v $p >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq podman runc mmdebstrap
done
if [ ! -f /etc/containers/containers.conf ]; then
  mkdir -p /etc/containers
  printf '[containers]\ndefault_ulimits = []\n\n[engine]\ncgroup_manager = "cgroupfs"\nruntime = "runc"\n' \
    >/etc/containers/containers.conf
fi
t0=$(date +%s)
if ! podman image exists docker.io/library/debian:12; then
  mmdebstrap --variant=apt bookworm "$work/bookworm.tar"
  podman import "$work/bookworm.tar" docker.io/library/debian:12
fi
$rebuild && podman build --runtime runc --network host -f deploy/Dockerfile -t hotbed-server .
t1=$(date +%s)
echo "image built in $((t1 - t0)) s"

port=50071
token=check-$(date +%s%N)
echo "$token operator" >"$work/tokens"
chmod 644 "$work/tokens"
podman volume create hotbed-check-data >/dev/null
start() {
  podman run -d --name hotbed-check --runtime runc --network host \
    -v hotbed-check-data:/data -v "$work/tokens:/etc/hotbed/tokens:ro" \
    --entrypoint /usr/local/bin/hotbed-server hotbed-server \
    --listen 0.0.0.0:$port --data /data --tokens /etc/hotbed/tokens --threads 2 >/dev/null
  for _ in $(seq 100); do
    "$cli" list --server 127.0.0.1:$port --token "$token" >/dev/null 2>&1 && return 0
    sleep 0.2
  done
  podman logs hotbed-check; return 1
}
start
# The demo bed, about 30 s of work, checkpointed every 10 ms of simulated time.
job=$("$cli" submit cases/demo.json --server 127.0.0.1:$port --token "$token" \
        --set numerics.duration_s=0.1 --set output.checkpoint_interval_s=0.01 | awk '{print $1}')
echo "submitted $job"
until "$cli" status "$job" --server 127.0.0.1:$port --token "$token" | grep -q "step [1-9]"; do
  sleep 0.5
done
sleep 5
"$cli" status "$job" --server 127.0.0.1:$port --token "$token"
podman stop --time 60 hotbed-check >/dev/null  # SIGTERM: the job checkpoints and stays RUNNING
podman rm hotbed-check >/dev/null
echo "container stopped with SIGTERM; starting it again on the same volume"
start
"$cli" watch "$job" --server 127.0.0.1:$port --token "$token" >/dev/null
state=$("$cli" status "$job" --server 127.0.0.1:$port --token "$token" | head -1)
echo "$state"
grep -q SUCCEEDED <<<"$state"
"$cli" fetch "$job" -o "$work/fetched" --server 127.0.0.1:$port --token "$token" >/dev/null
ls -la "$work/fetched"
echo "container check passed in $(($(date +%s) - t0)) s"
