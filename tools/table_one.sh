#!/usr/bin/env bash
# The comparison with 000 Table I in docs/table-one.md, every figure from the example projects T1..T5 x 3 sensors:
# the plain plan's landmarks, p_MC and p_run (`waymark validate`, 1000 episodes, seed 1), then the
# landmarks `waymark place --validate` needs for each guarantee (steps: p_MC meets p_min; run: p_run
# meets p_min; automatic episodes, seed 1). Writes nothing into the projects. Markdown on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
waymark="${1:-build/app/waymark}"
# shellcheck source=tools/common.sh
source tools/common.sh
echo "| task | sensor | landmarks | p_MC [95%] | p_run [95%] | --validate (steps) | --validate --guarantee run |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for f in projects/t[1-5]-*.json; do
  name=$(basename "$f" .json)
  task=${name%%-*}
  sensor=${name##*-}
  case "$name" in *range-bearing) sensor=range-bearing ;; *camera-marker) sensor=camera-marker ;; esac
  "$waymark" validate "$f" --episodes 1000 --seed 1 --json "$scratch/v.json" >/dev/null || true
  read -r pmc lo hi prun rlo rhi < <(python3 -c 'import json,sys; j=json.load(open(sys.argv[1]));
print(j["p_mc"], *j["interval"], j["p_run"], *j["p_run_interval"])' "$scratch/v.json")
  cells=()
  for g in steps run; do
    if "$waymark" place "$f" --validate --guarantee "$g" --seed 1 --rounds 8 -o "$scratch/p.json" >"$scratch/log" 2>&1
    then
      last=$(grep '^round' "$scratch/log" | tail -1)
      cells+=("$(landmarks "$scratch/p.json") ($(sed -E 's/.*p_MC ([0-9.]+).*p_run ([0-9.]+).*/p_MC \1, p_run \2/' <<<"$last"))")
    else
      cells+=("not reached in 8 rounds")
    fi
    rm -f "$scratch/p.json"
  done
  printf '| %s | %s | %s | %.4f [%.4f, %.4f] | %.3f [%.3f, %.3f] | %s | %s |\n' "$task" "$sensor" "$(landmarks "$f")" \
    "$pmc" "$lo" "$hi" "$prun" "$rlo" "$rhi" "${cells[0]}" "${cells[1]}"
done
