#!/usr/bin/env bash
# A throwaway PostgreSQL server for the test suite and the benchmarks (Debian's `postgresql`).
#
# usage: pg_test_server.sh start DIR [--durable]    initdb into DIR/data and start the server
#        pg_test_server.sh stop DIR                 stop it and remove DIR
#        pg_test_server.sh restart DIR              restart it (the app-reconnect test)
#        pg_test_server.sh halt DIR                 stop it, keeping DIR (an outage)
#        pg_test_server.sh resume DIR [--durable]   start a halted server again
#
# The server listens only on a Unix socket in DIR (no TCP port), with trust authentication for
# its one role `kicklab` (a superuser): only who can reach DIR can connect. It creates the
# database `kicklab`. Connect with postgresql:///kicklab?host=DIR&user=kicklab. PostgreSQL
# refuses to run as root, so under root the server runs as the unprivileged user `nobody` (DIR
# must then be where `nobody` can reach it, e.g. under /tmp). Without --durable the server does
# not fsync (tests only: a killed client or a restarted server loses nothing either way; only a
# machine crash would).
set -euo pipefail

cmd=${1:?usage: pg_test_server.sh start|stop|restart|halt|resume DIR [--durable]}
dir=${2:?usage: pg_test_server.sh start|stop|restart|halt|resume DIR [--durable]}
durable=${3:-}

bindir=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1 || true)
if [ -z "$bindir" ] || [ ! -x "$bindir/pg_ctl" ]; then
  echo "pg_test_server: no PostgreSQL server under /usr/lib/postgresql (install Debian's" \
    "postgresql: scripts/setup)" >&2
  exit 1
fi

as_server=()
if [ "$(id -u)" -eq 0 ]; then
  as_server=(setpriv --reuid=nobody --regid=nogroup --clear-groups --)
fi

pg_ctl() { "${as_server[@]}" "$bindir/pg_ctl" -D "$dir/data" "$@"; }

stop_server() {
  if [ -f "$dir/data/postmaster.pid" ]; then
    pg_ctl -m fast -w -t 60 stop >/dev/null 2>&1 || pg_ctl -m immediate -w stop >/dev/null 2>&1 || true
  fi
}

start_server() {
  local opts="-k $dir -c listen_addresses='' -c max_connections=200"
  [ "$durable" = "--durable" ] || opts="$opts -c fsync=off -c synchronous_commit=off -c full_page_writes=off"
  pg_ctl -o "$opts" -l "$dir/server.log" -w -t 60 start >/dev/null ||
    { cat "$dir/server.log" >&2; exit 1; }
}

case "$cmd" in
  start)
    stop_server
    rm -rf "$dir"
    mkdir -p "$dir"
    chmod 700 "$dir"
    [ ${#as_server[@]} -eq 0 ] || chown nobody:nogroup "$dir"
    "${as_server[@]}" "$bindir/initdb" -D "$dir/data" -U kicklab --auth=trust -E UTF8 \
      --locale=C --no-sync >"$dir/initdb.log" 2>&1 ||
      { cat "$dir/initdb.log" >&2; exit 1; }
    start_server
    "$bindir/createdb" -h "$dir" -U kicklab kicklab
    ;;
  restart)
    pg_ctl -m fast -w -t 60 restart >/dev/null
    ;;
  halt)
    stop_server
    ;;
  resume)
    start_server
    ;;
  stop)
    stop_server
    rm -rf "$dir"
    ;;
  *)
    echo "pg_test_server: unknown command '$cmd' (start, stop, restart, halt or resume)" >&2
    exit 2
    ;;
esac
