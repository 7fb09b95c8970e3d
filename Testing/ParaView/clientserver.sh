#!/bin/sh
# clientserver.sh TIMEOUT PV_RENDER_ARGS...: run inside `unshare -n` (a
# network namespace of our own, with only the loopback device): a pvserver
# on 127.0.0.1 and a free port, and pv_render.py in a pvpython client that
# connects to it.  Each under its own Xvfb; the server is stopped by its id.
set -u
timeout_s="$1"; shift
ip link set lo up || exit 1
port="$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
log="$(mktemp)"
xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' timeout "$timeout_s" \
  pvserver --hostname=127.0.0.1 --server-port="$port" > "$log" 2>&1 &
server=$!
i=0
until grep -q "Accepting connection" "$log"; do
  i=$((i + 1))
  if [ "$i" -gt 120 ] || ! kill -0 "$server" 2>/dev/null; then
    cat "$log"; echo "clientserver: the server did not start"; kill "$server" 2>/dev/null; exit 1
  fi
  sleep 1
done
xvfb-run -a -s '-screen 0 1280x1024x24 -noreset' timeout "$timeout_s" \
  pvpython "$@" --connect "127.0.0.1:$port"
rc=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
cat "$log"; rm -f "$log"
echo "clientserver: client exit $rc"
exit $rc
