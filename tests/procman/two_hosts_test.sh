#!/usr/bin/env bash
# Sheriff and deputies "robot" and "laptop" over real LCM. netns: each deputy in its own
# network namespace, a veth pair between them with multicast routed over it, the sheriff
# beside the laptop deputy. loopback: all three on this machine's loopback.
set -u
mode=$1
bin=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
tmp=$(mktemp -d /tmp/cairn_procman_XXXX)
id=$$
url="udpm://239.255.76.67:$((20000 + id % 20000))?ttl=0"
ns_robot="cairn_robot_$id"
ns_laptop="cairn_laptop_$id"
run_robot=()
run_laptop=()

cleanup() {
  pkill -9 -f -- "$tmp/" 2>/dev/null
  if [ "$mode" = netns ]; then ip netns del "$ns_robot" 2>/dev/null; ip netns del "$ns_laptop" 2>/dev/null; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

if [ "$mode" = netns ]; then
  [ "$(id -u)" -eq 0 ] || { echo "netns needs root"; exit 77; }
  ip netns add "$ns_robot" 2>/dev/null || { echo "no network namespaces here"; exit 77; }
  ip netns add "$ns_laptop"
  ip link add "vr$id" type veth peer name "vl$id"
  ip link set "vr$id" netns "$ns_robot"
  ip link set "vl$id" netns "$ns_laptop"
  # The two test hosts' own addresses on the link; multicast goes over the veth.
  ip -n "$ns_robot" addr add 10.77.0.1/24 dev "vr$id"
  ip -n "$ns_laptop" addr add 10.77.0.2/24 dev "vl$id"
  for pair in "$ns_robot vr$id" "$ns_laptop vl$id"; do
    set -- $pair
    ip -n "$1" link set lo up
    ip -n "$1" link set "$2" up multicast on
    ip -n "$1" route add 224.0.0.0/4 dev "$2"
  done
  # ttl=0 keeps multicast inside one network stack; the veth pair is a closed link
  # between our two namespaces only, so one hop (ttl=1) reaches the other host and
  # nothing beyond it.
  url="udpm://239.255.76.67:$((20000 + id % 20000))?ttl=1"
  run_robot=(ip netns exec "$ns_robot")
  run_laptop=(ip netns exec "$ns_laptop")
fi

# A deployment whose command lines name files in $tmp, so pgrep finds exactly ours.
cp configs/demo.yaml "$tmp/demo.yaml"
cat >"$tmp/deploy.yaml" <<YAML
name: two_hosts_test
hosts: [robot, laptop]
commands:
  - {name: demo, host: robot, group: drivers, exec: "$bin/cairn-demo --config $tmp/demo.yaml --lcm-url $url",
     env: [], working_directory: "", auto_start: true, restart: on_failure, depends_on: [], stop_timeout_s: 2.0}
  - {name: logger, host: laptop, group: logging, exec: "$bin/cairn-logger -q -f --lcm-url=$url $tmp/recorded.lcmlog",
     env: [], working_directory: "", auto_start: true, restart: on_failure, depends_on: [demo], stop_timeout_s: 2.0}
YAML
mkfifo "$tmp/sheriff.in"
exec 3<>"$tmp/sheriff.in"

start_deputy() {  # start_deputy HOST
  local -n run="run_$1"
  "${run[@]}" "$bin/cairn-deputy" --host "$1" --lcm-url "$url" --log-dir "$tmp/logs" --name "deputy_$1" \
    >>"$tmp/deputy_$1.out" 2>&1 &
  eval "deputy_$1=$!"
}
start_deputy robot
start_deputy laptop
"${run_laptop[@]}" "$bin/cairn-sheriff" --config "$tmp/deploy.yaml" --lcm-url "$url" <&3 >"$tmp/sheriff.out" 2>&1 &
sheriff=$!

demo_pattern="$tmp/demo.yaml"
logger_pattern="$tmp/recorded.lcmlog"
running_line() { grep -q "sheriff: $1@$2 running pid $3" "$tmp/sheriff.out"; }
latest_pid() { grep "sheriff: $1@" "$tmp/sheriff.out" | grep " running " | tail -1 | sed 's/.* pid \([0-9]*\).*/\1/'; }

wait_for 20 grep -q "sheriff: logger@laptop running" "$tmp/sheriff.out" || fail "the deployment did not start across both hosts"
wait_for 5 exactly 1 "$demo_pattern" || fail "expected one demo process"
echo "ok   both hosts run their commands (demo on robot, logger on laptop, after its dependency)"
wait_for 10 test -s "$tmp/recorded.lcmlog" || fail "the laptop's logger recorded nothing from the robot"
echo "ok   the laptop's logger records what the robot publishes"

old=$(latest_pid demo)
kill -9 "$old"
wait_for 15 bash -c "grep 'sheriff: demo@robot running' '$tmp/sheriff.out' | grep -vq 'pid $old\$'" ||
  fail "a killed command was not restarted"
echo "ok   a killed command is restarted (pid $old -> $(latest_pid demo))"

kill -9 "$deputy_robot"
wait_for 5 none_left "$demo_pattern" || fail "the robot's children outlived their killed deputy"
echo "ok   children die with a killed deputy"
start_deputy robot
wait_for 15 exactly 1 "$demo_pattern" || fail "a restarted deputy did not bring its command back"
sleep 2.5  # two more rounds of orders: still exactly one
exactly 1 "$demo_pattern" || fail "duplicate children after the deputy came back"
echo "ok   a restarted deputy rebuilds from the orders without duplicates"

echo "stop all" >&3
wait_for 15 none_left "$demo_pattern" || fail "stop all left the demo running"
wait_for 15 none_left "$logger_pattern" || fail "stop all left the logger running"
kill -INT "$deputy_robot" "$deputy_laptop" "$sheriff"
wait_for 10 none_left "$tmp/" || fail "processes left after stopping everything: $(pgrep -af -- "$tmp/")"
echo "ok   stop all, then SIGINT: no process left"
echo "procman two hosts ($mode): all checks passed"
