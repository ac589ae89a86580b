#!/usr/bin/env bash
# Runs a command against a fresh, private, local Ray cluster that cannot reach anything outside this
# machine: a head node with RAY_NUM_CPUS CPUs (default 2) inside a loopback-only network namespace
# (`unshare -n`, then `lo` up) and a PID namespace of its own (`-p -f --mount-proc`: the `ray stop`
# at the end sees this cluster's processes only, never another Ray on the machine, and whatever the
# cluster leaves behind dies with the namespace), usage statistics off, its files under a temporary
# --temp-dir, token authentication off for the head and the drivers alike (RAY_AUTH_MODE=disabled,
# so a stale ~/.ray/auth_token cannot make drivers fail). The command sees RAY_ADDRESS and the Ray venv's
# python as $RAY_PYTHON; the cluster is stopped and its files removed when it ends.
# By default a Ray head probes cloud-metadata addresses and posts usage statistics even offline: the
# namespace has no route to anywhere, so it cannot.
# Usage: scripts/ray-local.sh <command…>     e.g. scripts/ray-local.sh .venv/ray/bin/python scripts/sweep-ray.py plan.json --out r.csv
# Needs Linux, iproute2, and root (CI) or unprivileged user namespaces (then `unshare -rn`).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${QUADSIM_RAY_INSIDE:-}" != 1 ]; then
  [ "$#" -gt 0 ] || { sed -n '/^# Usage:/p' "$0" | sed 's/^# //' >&2; exit 2; }
  command -v unshare >/dev/null || { echo "ray-local: needs unshare (util-linux)" >&2; exit 1; }
  command -v ip >/dev/null || { echo "ray-local: needs ip (iproute2)" >&2; exit 1; }
  PY="$(bash scripts/setup-python.sh --ray | tail -n 1)"
  if [ "$(id -u)" -eq 0 ]; then NS=(unshare -n -p -f --mount-proc); else NS=(unshare -r -n -p -f --mount-proc); fi
  exec env QUADSIM_RAY_INSIDE=1 RAY_PYTHON="$PWD/${PY#./}" "${NS[@]}" bash "$0" "$@"
fi

ip link set lo up
TMP="$(mktemp -d /tmp/qs-ray.XXXXXX)"
RAY="$(dirname "$RAY_PYTHON")/ray"
export RAY_USAGE_STATS_ENABLED=0 RAY_AUTH_MODE=disabled
PORT=6379
cleanup() {
  "$RAY" stop --force >/dev/null 2>&1 || true
  rm -rf "$TMP"
}
trap cleanup EXIT
echo "ray-local: starting a head node (${RAY_NUM_CPUS:-2} CPUs, loopback only, --temp-dir $TMP)" >&2
"$RAY" start --head --node-ip-address 127.0.0.1 --port "$PORT" --num-cpus "${RAY_NUM_CPUS:-2}" \
  --temp-dir "$TMP" --include-dashboard false --disable-usage-stats >/dev/null
export RAY_ADDRESS="127.0.0.1:$PORT"
"$@"
