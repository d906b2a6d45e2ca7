#!/usr/bin/env bash
# cairn-procman up: one process runs the sheriff and a deputy for every host; a script
# waits for the deployment, and SIGINT stops every command before it exits.
set -u
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
tmp=$(mktemp -d /tmp/cairn_procman_up_XXXX)
trap 'pkill -9 -f -- "$tmp/" 2>/dev/null; rm -rf "$tmp"' EXIT
url="udpm://239.255.76.67:$((20000 + ($$ + 3) % 20000))?ttl=0"
cp configs/demo.yaml "$tmp/demo.yaml"
cat >"$tmp/deploy.yaml" <<YAML
name: up_test
hosts: [robot, laptop]
commands:
  - {name: demo, host: robot, group: sim, exec: "$bin/cairn-demo --config $tmp/demo.yaml --lcm-url $url",
     env: [], working_directory: "", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 2.0}
  - {name: logger, host: laptop, group: logging, exec: "$bin/cairn-logger -q -f --lcm-url=$url $tmp/up.lcmlog",
     env: [], working_directory: "", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 2.0}
  - {name: broken, host: laptop, group: tools, exec: "$tmp/no-such-program", env: [], working_directory: "",
     auto_start: true, restart: never, depends_on: [], stop_timeout_s: 1.0}
YAML
printf 'wait running sim 20\nwait running logging 20\nwait failed_to_start broken 20\nstatus\n' >"$tmp/script"
"$bin/cairn-procman" up "$tmp/deploy.yaml" --lcm-url "$url" --no-stdin --script "$tmp/script" \
  --log-dir "$tmp/logs" >"$tmp/sheriff.out" 2>&1 &
up=$!
wait_for 20 grep -q "^broken .*failed_to_start" "$tmp/sheriff.out" || fail "the status table never showed the deployment"
grep -q "^demo .*running" "$tmp/sheriff.out" || fail "demo not running"
grep -q "no-such-program: No such file or directory" "$tmp/sheriff.out" || fail "exec failure not reported"
echo "ok   all commands up, the broken one reported as failed_to_start"
wait_for 10 test -s "$tmp/logs/local/demo.log" || fail "no output captured under the log dir"
kill -INT "$up"
wait_for 15 none_left "$tmp/" || fail "processes left after SIGINT: $(pgrep -af -- "$tmp/")"
wait "$up" || fail "cairn-procman up exited with $?"
echo "ok   SIGINT stops every command and cairn-procman exits 0"
