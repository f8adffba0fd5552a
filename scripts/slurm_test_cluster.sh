#!/usr/bin/env bash
# A throw-away one-node Slurm cluster for tests: munged, slurmctld and slurmd, all run as root with
# every key, socket, config, state, spool, pid and log file inside one directory the caller gives.
# Nothing under /etc, /run or /var is read or written, and the daemons use free TCP ports chosen
# at each start, so it runs beside a system Slurm/munge and twice in a row.
#
#   scripts/slurm_test_cluster.sh start DIR   # creates DIR, starts the cluster, waits for an idle
#                                             # node, prints "export SLURM_CONF=DIR/slurm.conf"
#   scripts/slurm_test_cluster.sh status DIR  # the recorded daemons and what sinfo says
#   scripts/slurm_test_cluster.sh stop DIR    # cancels jobs, stops exactly the recorded PIDs
#
# start prints nothing but the export line on stdout (so `eval "$(... start DIR)"` works; the
# same line is in DIR/env); progress goes to stderr. When start cannot bring the cluster up (not
# root, a binary missing, a daemon exiting, the node not idle in time) it stops whatever it had
# started and exits 77 with one last stderr line "slurm_test_cluster: cannot start: <reason>".
# Every daemon's PID is in DIR/pids as "NAME PID"; stop kills only those (TERM, then KILL), after
# checking each still is the process started for DIR, plus any helper the daemons left whose
# working directory is DIR/run (slurmstepd, slurmscriptd). It never kills anything by name.
# See docs/slurm-test-cluster.md.
set -euo pipefail

readonly SKIP=77
readonly START_TIMEOUT=${SLURM_TEST_CLUSTER_START_TIMEOUT:-30}   # seconds until the node is idle
readonly STOP_TIMEOUT=10                                          # seconds between TERM and KILL

me=slurm_test_cluster
log() { echo "$me: $*" >&2; }

usage() {
  echo "usage: $0 {start|stop|status} DIR" >&2
  exit 2
}

[ $# -eq 2 ] || usage
cmd=$1
dir=$2
case $dir in
  /*) ;;
  *) dir=$(pwd)/$dir ;;
esac
dir=${dir%/}

# --- process bookkeeping ---------------------------------------------------------------------

# True while PID runs (a zombie counts as gone: it has exited, only its parent has not reaped it).
alive() {
  local stat state
  read -r stat 2>/dev/null < "/proc/$1/stat" || return 1
  state=${stat##*) }    # the fields after "(comm) ": state, ppid, ...
  state=${state%% *}
  [ -n "$state" ] && [ "$state" != Z ] && [ "$state" != X ]
}

# True when PID is alive and is the daemon started for this DIR: its command line names DIR.
ours() {
  alive "$1" || return 1
  tr '\0' ' ' < "/proc/$1/cmdline" 2>/dev/null | grep -qF -- "$dir/"
}

# Helpers the daemons forked (slurmstepd, slurmscriptd) have DIR/run as working directory, since
# the daemons are started there and nothing else uses it.
helpers() {
  local p
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [ "$p" = $$ ] && continue
    if [ "/proc/$p/cwd" -ef "$dir/run" ] && alive "$p"; then
      echo "$p"
    fi
  done
}

# Every descendant of the given PIDs (children first found, then theirs), from /proc/*/stat.
descendants() {
  local frontier=" $* " found=() file stat p pp changed=1
  local -A parent=()
  for file in /proc/[0-9]*/stat; do
    read -r stat 2>/dev/null < "$file" || continue
    p=${file#/proc/}
    p=${p%/stat}
    pp=${stat##*) }
    pp=${pp#* }
    parent[$p]=${pp%% *}
  done
  while [ $changed -eq 1 ]; do
    changed=0
    for p in "${!parent[@]}"; do
      case $frontier in *" $p "*) continue ;; esac
      case $frontier in
        *" ${parent[$p]} "*) frontier+="$p "; found+=("$p"); changed=1 ;;
      esac
    done
  done
  for p in "${found[@]}"; do alive "$p" && echo "$p"; done
  return 0
}

# Sends TERM to each PID, waits up to WAIT (default STOP_TIMEOUT) s, then KILLs what is left.
terminate() {
  local pids=("$@") p left deadline wait=${WAIT:-$STOP_TIMEOUT}
  [ ${#pids[@]} -gt 0 ] || return 0
  kill -TERM "${pids[@]}" 2>/dev/null || true
  deadline=$((SECONDS + wait))
  while :; do
    left=()
    for p in "${pids[@]}"; do alive "$p" && left+=("$p"); done
    [ ${#left[@]} -eq 0 ] && return 0
    [ $SECONDS -ge $deadline ] && break
    sleep 0.2
  done
  log "still running after TERM and ${wait}s, sending KILL: ${left[*]}"
  kill -KILL "${left[@]}" 2>/dev/null || true
  sleep 0.5
  for p in "${left[@]}"; do
    if alive "$p"; then log "could not kill $p"; return 1; fi
  done
}

# Stops the cluster recorded in DIR/pids: jobs first (so no job step outlives slurmd), then the
# daemons in reverse start order, then helpers left in DIR/run. Returns 1 if anything survived.
stop_cluster() {
  local name pid rc=0 stopped=() order=() h
  if [ ! -f "$dir/pids" ]; then
    log "nothing to stop: no $dir/pids"
    return 0
  fi
  if [ -f "$dir/slurm.conf" ] && grep -q '^slurmctld ' "$dir/pids" \
      && ours "$(awk '$1 == "slurmctld" {print $2}' "$dir/pids")"; then
    local jobs deadline
    jobs=$(SLURM_CONF=$dir/slurm.conf timeout 10 squeue -h -o %i 2>/dev/null || true)
    if [ -n "$jobs" ]; then
      log "cancelling jobs: $(echo "$jobs" | tr '\n' ' ')"
      # shellcheck disable=SC2086
      SLURM_CONF=$dir/slurm.conf timeout 10 scancel $jobs 2>/dev/null || true
      deadline=$((SECONDS + STOP_TIMEOUT))
      while [ $SECONDS -lt $deadline ] \
          && [ -n "$(SLURM_CONF=$dir/slurm.conf timeout 5 squeue -h -o %i 2>/dev/null || true)" ]; do
        sleep 0.5
      done
    fi
  fi
  while read -r name pid; do
    [ -n "${name:-}" ] && order=("$name:$pid" "${order[@]}")
  done < "$dir/pids"
  for entry in "${order[@]}"; do
    name=${entry%%:*}
    pid=${entry#*:}
    if ours "$pid"; then
      if terminate "$pid"; then stopped+=("$name($pid)"); else rc=1; fi
    else
      log "$name ($pid) was not running"
    fi
  done
  # Job steps slurmd left running (it was killed, or the jobs could not be cancelled): the job's
  # processes first (slurmstepd ignores TERM but ends once its job has), then the helpers.
  # shellcheck disable=SC2207
  local left=($(helpers)) tasks=()
  if [ ${#left[@]} -gt 0 ]; then
    # shellcheck disable=SC2207
    tasks=($(descendants "${left[@]}"))
    for h in "${left[@]}" "${tasks[@]}"; do
      log "stopping left-over process $h: $(tr '\0' ' ' < "/proc/$h/cmdline" 2>/dev/null)"
    done
    if [ ${#tasks[@]} -gt 0 ]; then
      if terminate "${tasks[@]}"; then stopped+=("job processes(${tasks[*]})"); else rc=1; fi
    fi
    # shellcheck disable=SC2207
    left=($(helpers))
    if [ ${#left[@]} -gt 0 ]; then
      # slurmstepd ignores TERM and, without slurmd, does not end by itself.
      if WAIT=2 terminate "${left[@]}"; then stopped+=("helpers(${left[*]})"); else rc=1; fi
    else
      stopped+=("helpers (ended with their jobs)")
    fi
  fi
  log "stopped: ${stopped[*]:-nothing}"
  return $rc
}

# --- start -----------------------------------------------------------------------------------

owns_dir=0   # set once start made DIR/pids: only then may fail() stop what DIR/pids names
fail() {
  local reason=$1
  local f
  if [ $owns_dir -eq 1 ] && [ -s "$dir/pids" ]; then
    for f in munged.stderr slurmctld.log slurmd.log; do
      [ -s "$dir/$f" ] && { echo "--- last lines of $dir/$f" >&2; tail -n 6 "$dir/$f" >&2; }
    done
    stop_cluster || true
  fi
  log "cannot start: ${reason% }"
  exit $SKIP
}

# Local TCP ports in use in any state (LISTEN, ESTABLISHED, TIME_WAIT, ...), one per line.
used_ports() {
  local hex
  cat /proc/net/tcp /proc/net/tcp6 2>/dev/null \
    | awk '$2 ~ /:/ { n = split($2, a, ":"); print a[n] }' | sort -u \
    | while read -r hex; do echo $((16#$hex)); done
}

# Echoes N distinct free ports from 20000..32767 (below Linux's default ephemeral range, so an
# outgoing connection does not take one between this choice and the daemon's bind).
free_ports() {
  local n=$1 used p tries=0 chosen=()
  local lo=20000 hi=32767 eph_lo
  eph_lo=$(awk '{print $1}' /proc/sys/net/ipv4/ip_local_port_range 2>/dev/null || echo 32768)
  [ "$eph_lo" -gt $((lo + 1000)) ] && [ "$eph_lo" -le $hi ] && hi=$((eph_lo - 1))
  used=" $(used_ports | tr '\n' ' ') "
  while [ ${#chosen[@]} -lt "$n" ]; do
    tries=$((tries + 1))
    [ $tries -le 1000 ] || return 1
    p=$((lo + (RANDOM * 32768 + RANDOM) % (hi - lo + 1)))
    case "$used ${chosen[*]} " in *" $p "*) continue ;; esac
    chosen+=("$p")
  done
  echo "${chosen[@]}"
}

# The plugin directory Debian's Slurm was built with, to check which select plugins exist.
select_plugin() {
  local d
  for d in /usr/lib/x86_64-linux-gnu/slurm-wlm /usr/lib/*-linux-gnu*/slurm-wlm /usr/lib*/slurm \
      /usr/local/lib/slurm; do
    if [ -e "$d/select_cons_tres.so" ]; then echo cons_tres; return; fi
  done
  echo linear
}

# Waits until the daemon wrote its pid file; fails if it exits first.
await_pidfile() {
  local name=$1 pid=$2 file=$3 deadline=$((SECONDS + 15))
  while [ ! -s "$file" ]; do
    alive "$pid" || fail "$name exited during startup: $(tail -n 3 "$dir/$name.stderr" 2>/dev/null | tr '\n' ' ')"
    [ $SECONDS -lt $deadline ] || fail "$name wrote no pid file ($file) within 15s"
    sleep 0.1
  done
  [ "$(cat "$file")" = "$pid" ] || log "note: $file says $(cat "$file"), started PID is $pid"
}

# Starts NAME in the foreground (-D / -F, so its PID is known at once and recorded before anything
# else can go wrong) in its own session, with DIR/run as working directory. Called in $(...): the
# record in DIR/pids is what tells fail() and stop what to stop.
launch() {
  local name=$1
  shift
  (cd "$dir/run" && exec setsid "$@" >"$dir/$name.stderr" 2>&1 </dev/null) &
  local pid=$!
  echo "$name $pid" >> "$dir/pids"
  echo "$pid"
}

start_cluster() {
  local t0=$SECONDS
  trap 'fail "interrupted"' INT TERM
  [ "$(id -u)" -eq 0 ] || fail "not root (munged and slurmd run as root here)"
  local b
  for b in munged munge slurmctld slurmd sinfo sbatch squeue scontrol scancel setsid; do
    command -v "$b" >/dev/null || fail "$b not found (install slurm-wlm and munge: scripts/setup.sh)"
  done
  if [ -e "$dir" ]; then
    [ -d "$dir" ] || fail "$dir exists and is not a directory"
    [ -z "$(ls -A "$dir")" ] || fail "$dir is not empty (give a fresh directory, e.g. from mktemp -d)"
  fi
  mkdir -p "$dir" || fail "cannot create $dir"
  # munged insists that every directory above its socket be searchable by all (o+x) and that
  # none be writable by others unless sticky: DIR is 0711, its socket directory 0755.
  chmod 0711 "$dir"
  local a=$dir
  while [ "$a" != / ] && [ -n "$a" ]; do
    a=$(dirname "$a")
    if [ "$(stat -c %A "$a" | cut -c10)" = - ]; then
      fail "$a is not searchable by others (o+x), which munged requires above its socket"
    fi
  done
  mkdir -m 0755 "$dir/munge"
  mkdir -m 0700 "$dir/state" "$dir/spool" "$dir/run"
  local socket=$dir/munge/munge.socket
  [ ${#socket} -lt 100 ] || fail "socket path too long for a unix socket (${#socket} chars): $socket"
  : > "$dir/pids"
  owns_dir=1

  # munge key: mungekey(8) of munge 0.5.15; dd from /dev/urandom where it is missing.
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$dir/munge.key" 2>/dev/null || fail "mungekey could not create $dir/munge.key"
  else
    dd if=/dev/urandom of="$dir/munge.key" bs=1 count=1024 status=none || fail "cannot write $dir/munge.key"
  fi
  chmod 0400 "$dir/munge.key"

  local pid
  pid=$(launch munged munged --foreground --key-file="$dir/munge.key" --socket="$socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed")
  await_pidfile munged "$pid" "$dir/munged.pid"
  local deadline=$((SECONDS + 10))
  until munge --socket="$socket" -n 2>/dev/null | unmunge --socket="$socket" >/dev/null 2>&1; do
    alive "$pid" || fail "munged exited: $(tail -n 3 "$dir/munged.stderr" | tr '\n' ' ')"
    [ $SECONDS -lt $deadline ] || fail "munged does not answer on $socket"
    sleep 0.2
  done
  log "munged $pid on $socket"

  local host cpus mem_mb margin real_mem ports ctld_port d_port select select_params
  host=$(hostname -s) || fail "hostname -s failed"
  cpus=$(nproc)
  mem_mb=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
  margin=$((mem_mb / 20 > 512 ? mem_mb / 20 : 512))   # 5%, at least 512 MB, left for the OS
  real_mem=$((mem_mb - margin > 100 ? mem_mb - margin : 100))
  ports=$(free_ports 2) || fail "found no free TCP ports"
  read -r ctld_port d_port <<< "$ports"
  select=$(select_plugin)
  if [ "$select" = cons_tres ]; then select_params=SelectTypeParameters=CR_CPU; else select_params=; fi
  : > "$dir/plugstack.conf"

  cat > "$dir/slurm.conf" <<EOF
# Written by scripts/slurm_test_cluster.sh for a throw-away one-node test cluster.
ClusterName=cartpoletest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
PlugStackConfig=$dir/plugstack.conf
# No cgroups in CI containers: track job processes through /proc and bind no tasks.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/$select
$select_params
SlurmdParameters=config_overrides
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
# Schedule as soon as a job is submitted or ends (the default batches for 3 s), keeping tests short.
SchedulerParameters=batch_sched_delay=0
# Debian installs no mail(1) with --no-install-recommends; jobs here never ask for mail anyway.
MailProg=/bin/true
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$real_mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf

  pid=$(launch slurmctld slurmctld -D -f "$dir/slurm.conf")
  await_pidfile slurmctld "$pid" "$dir/slurmctld.pid"
  log "slurmctld $pid on port $ctld_port (select/$select)"
  pid=$(launch slurmd slurmd -D -f "$dir/slurm.conf")
  await_pidfile slurmd "$pid" "$dir/slurmd.pid"
  log "slurmd $pid on port $d_port, node $host: $cpus CPUs, ${real_mem} MB"

  local state='' name
  deadline=$((SECONDS + START_TIMEOUT))
  while :; do
    state=$(timeout 5 sinfo -h -n "$host" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    while read -r name pid; do
      alive "$pid" || fail "$name exited: $(tail -n 3 "$dir/$name.stderr" 2>/dev/null | tr '\n' ' ')"
    done < "$dir/pids"
    [ $SECONDS -lt $deadline ] || fail "node $host not idle after ${START_TIMEOUT}s (sinfo: ${state:-no answer})"
    sleep 0.3
  done
  echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
  log "cluster up in $((SECONDS - t0))s: node $host idle; daemons in $dir/pids"
  echo "export SLURM_CONF=$dir/slurm.conf"
}

status_cluster() {
  local name pid rc=0
  [ -f "$dir/pids" ] || { echo "no cluster in $dir (no pids file)"; return 1; }
  while read -r name pid; do
    if ours "$pid"; then echo "$name $pid running"; else echo "$name $pid not running"; rc=1; fi
  done < "$dir/pids"
  if [ $rc -eq 0 ]; then
    SLURM_CONF=$dir/slurm.conf timeout 10 sinfo || rc=1
    SLURM_CONF=$dir/slurm.conf timeout 10 squeue || rc=1
  fi
  return $rc
}

case $cmd in
  start) start_cluster ;;
  stop) stop_cluster ;;
  status) status_cluster ;;
  *) usage ;;
esac
