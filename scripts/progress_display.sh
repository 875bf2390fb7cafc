# shellcheck shell=bash
# Sourced by run_main.sh and run_repetitions.sh: the one-line progress display of a run on a
# terminal, beside the evolver's log lines. On a terminal the display (progress_display.py, in the
# background) redraws the last line in place, and each log line first clears it; otherwise (CI, a
# log file) there is no display and the log lines pass unchanged. The display only reads the
# progress topic: if it fails or dies, the run goes on.

progress_tty=false
if [ -t 1 ] && [ "${LAMARCK_PROGRESS_DISPLAY:-1}" != 0 ]; then
  progress_tty=true
fi
progress_display_pid=""

# progress_display_start TOPIC: starts the display of TOPIC (e.g. /lamarckian_1/progress).
progress_display_start() {
  $progress_tty || return 0
  # Its errors (e.g. when the master goes away at the end of the run) are of no interest here.
  lamarck_evolution/scripts/progress_display.py "$1" 2>/dev/null &
  progress_display_pid=$!
}

# progress_display_stop: ends the display; its last line stays on the terminal.
progress_display_stop() {
  if [ -n "$progress_display_pid" ]; then
    kill "$progress_display_pid" 2>/dev/null || true
    wait "$progress_display_pid" 2>/dev/null || true
    progress_display_pid=""
  fi
}
trap progress_display_stop EXIT

# progress_log_filter: the evolver's lines and errors of roslaunch's output (stdin), line by line.
progress_log_filter() {
  if $progress_tty; then
    grep --line-buffered -E "evolver: |ERROR|FATAL" | sed -u "s/^/$(printf '\r\033[K')/"
  else
    grep --line-buffered -E "evolver: |ERROR|FATAL"
  fi
}
