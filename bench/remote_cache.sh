#!/usr/bin/env bash
# The shared cache (issue 32) on loopback: Debian's nginx with WebDAV (as docs/cache.md "Shared cache"
# configures it) in a temporary prefix, and the whole matrix (`shaderbake build`) as
#   miss          empty local cache, empty server: compile, write both
#   local hit     the same local cache again
#   remote hit    an empty local cache, the server full (process start included)
# each with 1 and with CLIENTS processes at once (each its own local cache). Prints Markdown
# rows: the processes' wall ms (median and slowest), and the bytes the tool says it received
# from and sent to the server (per process).
# Usage: bash bench/remote_cache.sh [TOOL] [CLIENTS=8] [extra build args, e.g. --no-driver-check]
set -euo pipefail
source "$(dirname "$0")/lib.sh"  # cd to the root; $tool, $work
clients=${2:-8}
shift 2 || shift $#
chmod 755 "$work"  # the nginx worker (nobody) passes through it
export MESA_SHADER_CACHE_DISABLE=true
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
mkdir -p "$work/nginx/root" "$work/nginx/tmp"
user=""
if [ "$(id -u)" -eq 0 ]; then
  chown nobody:nogroup "$work/nginx/root" "$work/nginx/tmp"
  user="user nobody nogroup;"
fi
cat > "$work/nginx/nginx.conf" <<CONF
$user
worker_processes 2;
pid $work/nginx/nginx.pid;
error_log $work/nginx/error.log;
events { worker_connections 256; }
http {
  access_log off;
  client_body_temp_path $work/nginx/tmp;
  proxy_temp_path $work/nginx/tmp; fastcgi_temp_path $work/nginx/tmp;
  uwsgi_temp_path $work/nginx/tmp; scgi_temp_path $work/nginx/tmp;
  server {
    listen 127.0.0.1:$port;
    client_max_body_size 64m;
    location / {
      root $work/nginx/root;
      dav_methods PUT DELETE;
      create_full_put_path on;
      dav_access user:rw;
    }
  }
}
CONF
nginx -p "$work/nginx" -c "$work/nginx/nginx.conf" -e "$work/nginx/error.log"
trap 'kill "$(cat "$work/nginx/nginx.pid")"; rm -rf "$work"' EXIT
url="http://127.0.0.1:$port"
for _ in $(seq 50); do curl -s -o /dev/null "$url/" && break; sleep 0.1; done

# run N LABEL CACHE_PREFIX: N builds at once, cache dirs CACHE_PREFIX0.., one Markdown row.
run() {
  local n=$1 label=$2 prefix=$3 i
  shift 3
  for i in $(seq 0 $((n - 1))); do
    (
      start=$(date +%s%N)
      "$tool" build -o "$work/out-$label-$n-$i" --cache "$prefix$i" --cache-url "$url" "$@" \
        > "$work/log-$label-$n-$i" 2>&1 || { cat "$work/log-$label-$n-$i"; exit 1; }
      echo $(( ($(date +%s%N) - start) / 1000000 )) > "$work/ms-$label-$n-$i"
    ) &
  done
  wait
  local ms stats
  ms=$(cat "$work"/ms-"$label"-"$n"-* | sort -n)
  stats=$(grep -h "^cache:" "$work"/log-"$label"-"$n"-* | head -1)
  for i in $(seq 0 $((n - 1))); do
    cmp -s "$work/out-$label-$n-$i/manifest.json" "$work/out-miss-1-0/manifest.json" ||
      { echo "outputs differ: $label $n $i"; exit 1; }
  done
  echo "| $label | $n | $(echo "$ms" | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}') | $(echo "$ms" | tail -1) | ${stats#cache: } |"
}
shift_args=("$@")
echo "| case | clients | wall ms (median) | wall ms (slowest) | tool's stats line (one process) |"
echo "|---|---|---|---|---|"
set -- "${shift_args[@]}"
run 1 miss "$work/c-miss1-" "$@"
run 1 local "$work/c-miss1-" "$@"
run 1 remote "$work/c-remote1-" "$@"
rm -rf "$work/nginx/root/ac" "$work/nginx/root/cas"
run "$clients" miss "$work/c-miss$clients-" "$@"
run "$clients" local "$work/c-miss$clients-" "$@"
run "$clients" remote "$work/c-remote$clients-" "$@"
for i in 0; do
  cmp -s <(cd "$work/out-remote-1-0" && find . -type f -exec sha256sum {} + | sort) \
    <(cd "$work/out-miss-1-0" && find . -type f -exec sha256sum {} + | sort) &&
    echo "remote hit outputs byte-identical to the miss: yes"
done
echo "server: $(find "$work/nginx/root" -type f | wc -l) files, $(du -sb "$work/nginx/root" | cut -f1) bytes"
