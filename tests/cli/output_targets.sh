#!/usr/bin/env bash
# CLI tests of where --out writes: usage
#   output_targets.sh EXE WORK_DIR CASE
# runs the real cavoid-sweep against one kind of output target in a fresh WORK_DIR and
# checks the exit status, the message and what is left on disk. Exit 0 pass, 1 fail,
# 77 skipped (needs root).
#
# Device cases use private device nodes (mknod, same numbers as /dev/null and /dev/full)
# when run as root: the defect under test replaced device nodes by regular files, and a
# regression must not be able to damage the machine's own /dev.
set -u

exe=$1
work=$2
case_name=$3
quick=(--regime leo --method closed --step-s 3600 --quiet)
# A run that takes minutes (NLopt at every one of ~5e5 burn times): interrupted below.
long=(--regime leo --method both --step-s 0.5 --from-h 72 --to-h 0.05 --quiet)

fail() {
  echo "FAIL [$case_name]: $*" >&2
  exit 1
}

rm -rf "$work"
mkdir -p "$work"
cd "$work" || fail "cannot enter $work"

# run ARGS...: runs cavoid-sweep, sets $status and $output (stdout+stderr).
run() {
  output=$("$exe" "$@" 2>&1)
  status=$?
}

expect_status() {
  [ "$status" -eq "$1" ] || fail "expected exit $1, got $status: $output"
}

expect_text() {
  case "$output" in
    *"$1"*) ;;
    *) fail "message lacks '$1': $output" ;;
  esac
}

# No temporary file (ours: .cavoid-*; the old scheme: *.tmp.*) may be left in the directory.
expect_no_temporary() {
  local dir=${1:-.}
  local left
  left=$(find "$dir" -maxdepth 1 \( -name '.cavoid-*' -o -name '*.tmp.*' \) -print)
  [ -z "$left" ] || fail "temporary files left behind: $left"
}

is_csv() {
  head -n 1 "$1" 2>/dev/null | grep -q '^regime,t_before_tca_s,dv_min_mps'
}

device() {  # device NAME MINOR: a char device 1:MINOR to write to
  if [ "$(id -u)" -eq 0 ]; then
    mknod -m 666 "$1" c 1 "$2" || fail "mknod $1"
    echo "$work/$1"
  else
    echo "/dev/$1"
  fi
}

require_root() {
  if [ "$(id -u)" -ne 0 ]; then
    echo "SKIP [$case_name]: needs root"
    exit 77
  fi
}

# interrupt SIGNAL: starts the long run writing big.csv, waits until its temporary file
# exists, sends SIGNAL, and checks the run died by that signal.
interrupt() {
  local signal=$1
  local before
  before=$(ls -A)
  set -m  # its own process group, so SIGINT is not ignored as for a background job
  "$exe" "${long[@]}" --out big.csv >run.log 2>&1 &
  local pid=$!
  set +m
  local waited=0
  until [ "$(ls -A | grep -v -x -e run.log -e big.csv)" != "$(echo "$before" | grep -v -x -e big.csv)" ]; do
    sleep 0.1
    waited=$((waited + 1))
    [ "$waited" -lt 200 ] || {
      kill -KILL "$pid"
      fail "no temporary file appeared within 20 s"
    }
  done
  sleep 1
  kill -s "$signal" "$pid" || fail "the run ended before it could be interrupted: $(cat run.log)"
  wait "$pid"
  status=$?
  local expected=$((128 + $(kill -l "$signal")))
  [ "$status" -eq "$expected" ] || fail "expected exit $expected (killed by $signal), got $status: $(cat run.log)"
  rm -f run.log
  expect_no_temporary
}

case $case_name in
  dev_null)
    null=$(device null 3)
    run "${quick[@]}" --out "$null"
    expect_status 0
    [ -c "$null" ] || fail "$null is no longer a character device: $(ls -l "$null")"
    expect_no_temporary "$(dirname "$null")"
    ;;
  dev_full)
    full=$(device full 7)
    run "${quick[@]}" --out "$full"
    expect_status 1
    expect_text "$full"
    expect_text "No space left on device"
    [ -c "$full" ] || fail "$full is no longer a character device"
    ;;
  fifo)
    mkfifo pipe
    cat pipe >received &
    reader=$!
    run "${quick[@]}" --out pipe
    if [ ! -p pipe ]; then
      kill "$reader"  # still waiting on the replaced FIFO
      fail "the FIFO was replaced: $(ls -l pipe)"
    fi
    wait "$reader"
    expect_status 0
    is_csv received || fail "nothing came through the FIFO"
    ;;
  stdout_link)
    # A private link to /proc/self/fd/1, as /dev/stdout is: writes to the open stdout.
    ln -s /proc/self/fd/1 stdout-link
    "$exe" "${quick[@]}" --out stdout-link >captured 2>err.log
    status=$?
    output=$(cat err.log)
    expect_status 0
    [ -L stdout-link ] || fail "the link was replaced"
    is_csv captured || fail "standard output did not get the CSV: $(head -c 200 captured)"
    ;;
  stdout_dash)
    "$exe" "${quick[@]}" --out - >captured 2>err.log
    status=$?
    output=$(cat err.log)
    expect_status 0
    is_csv captured || fail "standard output did not get the CSV"
    ;;
  symlink)
    mkdir real
    echo old >real/target.csv
    chmod 600 real/target.csv
    ln -s real/target.csv link.csv
    run "${quick[@]}" --out link.csv
    expect_status 0
    [ -L link.csv ] || fail "the symlink was replaced by a regular file"
    [ "$(readlink link.csv)" = real/target.csv ] || fail "the symlink changed"
    is_csv real/target.csv || fail "the file the link points to was not written"
    [ "$(stat -c %a real/target.csv)" = 600 ] || fail "mode changed to $(stat -c %a real/target.csv)"
    ln -s real/new.csv dangling.csv
    run "${quick[@]}" --out dangling.csv
    expect_status 0
    [ -L dangling.csv ] && is_csv real/new.csv || fail "a dangling link did not create its target"
    expect_no_temporary
    expect_no_temporary real
    ;;
  mode_kept)
    echo old >out.csv
    chmod 600 out.csv
    run "${quick[@]}" --out out.csv
    expect_status 0
    is_csv out.csv || fail "not replaced"
    [ "$(stat -c %a out.csv)" = 600 ] || fail "mode 600 became $(stat -c %a out.csv)"
    ;;
  owner_kept)
    require_root
    echo old >out.csv
    chown 65534:65534 out.csv
    chmod 640 out.csv
    run "${quick[@]}" --out out.csv
    expect_status 0
    is_csv out.csv || fail "not replaced"
    [ "$(stat -c '%u:%g %a' out.csv)" = "65534:65534 640" ] || fail "owner/mode became $(stat -c '%u:%g %a' out.csv)"
    ;;
  hard_link)
    echo old >a.csv
    ln a.csv b.csv
    run "${quick[@]}" --out a.csv
    expect_status 0
    is_csv a.csv && is_csv b.csv || fail "a hard link was broken: the other name kept the old content"
    [ "$(stat -c %h a.csv)" = 2 ] || fail "link count is $(stat -c %h a.csv)"
    expect_no_temporary
    ;;
  long_name)
    name=$(printf 'n%.0s' $(seq 250)).csv  # 254 characters: valid on every Linux file system
    run "${quick[@]}" --out "$name"
    expect_status 0
    is_csv "$name" || fail "the 254-character name was not written: $output"
    expect_no_temporary
    ;;
  empty_path)
    run "${quick[@]}" --out ''
    expect_status 2
    expect_text "is empty"
    [ -z "$(ls -A)" ] || fail "files left: $(ls -A)"
    ;;
  directory)
    mkdir dir
    echo keep >dir/keep
    run "${quick[@]}" --out dir
    [ "$status" -eq 1 ] || [ "$status" -eq 2 ] || fail "expected exit 1 or 2, got $status: $output"
    expect_text "'dir'"
    expect_text "Is a directory"
    [ -d dir ] && [ "$(ls -A dir)" = keep ] && [ "$(cat dir/keep)" = keep ] || fail "the directory was changed"
    expect_no_temporary
    ;;
  interrupted_new)
    interrupt TERM
    [ ! -e big.csv ] || fail "an interrupted run left big.csv"
    [ -z "$(ls -A)" ] || fail "files left: $(ls -A)"
    ;;
  interrupted_existing)
    printf 'precious,content\n1,2\n' >big.csv
    cp big.csv big.expected
    interrupt TERM
    cmp -s big.csv big.expected || fail "the existing big.csv was changed"
    ;;
  interrupted_sigint)
    interrupt INT
    [ -z "$(ls -A)" ] || fail "files left: $(ls -A)"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "PASS [$case_name]"
