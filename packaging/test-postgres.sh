#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A throw-away PostgreSQL 15 server for the repository tests (Debian `postgresql`).
#   packaging/test-postgres.sh start   initialise (if needed) and start; prints the URL on stdout
#   packaging/test-postgres.sh stop    stop the server and delete its data folder
#   packaging/test-postgres.sh url     print the URL
# The server listens on 127.0.0.1 only, on a fixed non-default port, with its data and socket
# in /tmp. As root it runs the server as the `postgres` system user (PostgreSQL refuses root).
# Use:  export NEUROHAND_TEST_PG_URL="$(packaging/test-postgres.sh start)"
set -euo pipefail

PORT="${NEUROHAND_TEST_PG_PORT:-55432}"
BASE="${NEUROHAND_TEST_PG_DIR:-/tmp/neurohand-test-pg-$PORT}"
DATA="$BASE/data"
LOG="$BASE/server.log"
ROLE=neurohand
PASSWORD=neurohand
DATABASE=neurohand_test
URL="postgresql://$ROLE:$PASSWORD@127.0.0.1:$PORT/$DATABASE"

BIN=""
for v in 15 16 17 14 13; do
    if [ -x "/usr/lib/postgresql/$v/bin/pg_ctl" ]; then BIN="/usr/lib/postgresql/$v/bin"; break; fi
done
if [ -z "$BIN" ]; then
    echo "test-postgres: PostgreSQL server binaries not found (apt-get install postgresql)" >&2
    exit 1
fi

# Runs a command as the server's owner.
as_owner() {
    if [ "$(id -u)" -eq 0 ]; then
        # runuser keeps no environment except what we pass; cd somewhere postgres may read.
        (cd /tmp && runuser -u postgres -- "$@")
    else
        "$@"
    fi
}

psql_admin() {
    as_owner "$BIN/psql" -X -q -v ON_ERROR_STOP=1 -h "$BASE" -p "$PORT" -U postgres -d postgres "$@"
}

start() {
    mkdir -p "$BASE"
    if [ "$(id -u)" -eq 0 ]; then chown postgres: "$BASE"; fi
    chmod 700 "$BASE"
    if [ ! -s "$DATA/PG_VERSION" ]; then
        as_owner "$BIN/initdb" -D "$DATA" -U postgres --auth-local=trust --auth-host=scram-sha-256 --encoding=UTF8 --locale=C.UTF-8 \
            >"$BASE/initdb.log" 2>&1 || { cat "$BASE/initdb.log" >&2; exit 1; }
    fi
    if ! as_owner "$BIN/pg_ctl" -D "$DATA" status >/dev/null 2>&1; then
        # fsync off: a test cluster, thrown away afterwards; tests get fast commits.
        as_owner "$BIN/pg_ctl" -D "$DATA" -l "$LOG" -w -t 60 start \
            -o "-c listen_addresses=127.0.0.1 -p $PORT -k $BASE -c fsync=off -c max_connections=100" \
            >/dev/null || { cat "$LOG" >&2; exit 1; }
    fi
    # Role and database for the tests (idempotent).
    psql_admin -c "DO \$\$ BEGIN
        IF NOT EXISTS (SELECT FROM pg_roles WHERE rolname = '$ROLE') THEN
            CREATE ROLE $ROLE LOGIN PASSWORD '$PASSWORD';
        END IF; END \$\$;" >/dev/null
    if ! psql_admin -tAc "SELECT 1 FROM pg_database WHERE datname = '$DATABASE'" | grep -q 1; then
        psql_admin -c "CREATE DATABASE $DATABASE OWNER $ROLE" >/dev/null
    fi
    echo "$URL"
}

stop() {
    if [ -s "$DATA/PG_VERSION" ]; then
        as_owner "$BIN/pg_ctl" -D "$DATA" -w -t 60 -m fast stop >/dev/null 2>&1 || true
    fi
    rm -rf "$BASE"
    echo "test-postgres: stopped, $BASE removed" >&2
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    url) echo "$URL" ;;
    *)
        echo "usage: $0 start|stop|url" >&2
        exit 2
        ;;
esac
