#!/bin/sh
# Issue 47 point 1: under a real X server every key press counts, whatever the frame time. The editor opens a
# copy of PROJECT under Xvfb; xdotool adds four landmarks with the Landmark tool (clicks on arrival, at a
# person's pace), then sends bursts 10 ms apart: Ctrl+Z Ctrl+Z Ctrl+S must save two landmarks fewer; two more
# Ctrl+Z and two Ctrl+Y must come back to the saved state, and the title then drops its "*".
# Exit 77 (skipped) when xvfb-run or xdotool is not installed.
set -eu
waymark="$1"; project="$2"; work="$3"
command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not installed: skipped"; exit 77; }
command -v xdotool >/dev/null 2>&1 || { echo "xdotool not installed: skipped"; exit 77; }
mkdir -p "$work"
cp "$project" "$work/burst.json"
count() { python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['landmarks']))" "$1"; }
n=$(count "$work/burst.json")
cat > "$work/drive.sh" <<'DRIVE'
set -eu
"$WAYMARK" "$WORK/burst.json" --no-config --size 1500x950 >"$WORK/editor.log" 2>&1 &
ed=$!
win=""
for i in $(seq 100); do win=$(xdotool search --name '^Waymark' 2>/dev/null | head -1) && [ -n "$win" ] && break; sleep 0.1; done
[ -n "$win" ] || { echo "no editor window; its output:"; cat "$WORK/editor.log"; kill $ed 2>/dev/null; exit 1; }
sleep 2
title() { xdotool getwindowname "$win"; }
# Waits (up to 30 s: the suite runs beside other tests on two cores) until the title does ($1 = yes) or does
# not ($1 = no) end in '*'. The presses are queued either way; only the check must not come too early.
until_unsaved() {
  for i in $(seq 120); do
    case "$(title)" in *' *') [ "$1" = yes ] && return 0 ;; *) [ "$1" = no ] && return 0 ;; esac
    sleep 0.25
  done
}
xdotool mousemove 50 87; sleep 0.3; xdotool click 1; sleep 0.3  # the Landmark tool
for x in 700 760 820 880; do xdotool mousemove $x 500; sleep 0.15; xdotool click 1; sleep 0.3; done
until_unsaved yes; sleep 1
echo "after the clicks: $(title)"
xdotool key --delay 10 ctrl+z ctrl+z ctrl+s
until_unsaved no; sleep 1
echo "after the first burst: $(title)"
# Back at the saved state the title reads as before the burst: no state to wait for, so a generous pause.
xdotool key --delay 10 ctrl+z ctrl+z ctrl+y ctrl+y
sleep 5
echo "after the second burst: $(title)"
kill $ed
DRIVE
out=$(HOME="$(mktemp -d)" WAYMARK="$waymark" WORK="$work" xvfb-run -a -s "-screen 0 1600x1000x24" sh "$work/drive.sh") ||
  { echo "$out"; exit 1; }
echo "$out"
after_clicks=$(echo "$out" | sed -n 's/^after the clicks: //p')
after_first=$(echo "$out" | sed -n 's/^after the first burst: //p')
after_second=$(echo "$out" | sed -n 's/^after the second burst: //p')
saved=$(count "$work/burst.json")
fail=0
case "$after_clicks" in *' *') ;; *) echo "FAIL: four landmarks added, yet the title says nothing is unsaved"; fail=1 ;; esac
[ "$saved" -eq $((n + 2)) ] || { echo "FAIL: saved $saved landmarks, expected $((n + 2)) (4 added, 2 undone)"; fail=1; }
case "$after_first" in *' *') echo "FAIL: just saved, yet the title says unsaved"; fail=1 ;; esac
case "$after_second" in *' *') echo "FAIL: back at the saved state, yet the title still has its '*'"; fail=1 ;; esac
[ $fail -eq 0 ] && echo "ok: $n landmarks, 4 added, the bursts counted every press"
exit $fail
