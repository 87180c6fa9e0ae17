#!/usr/bin/env bash
# scripts/trajectory-tolerances.sh SHARP [FIRST_SEED LAST_SEED]: measures the float form's trajectory
# against the fixed form's in independent flights of issue 8's three scenarios
# (examples/guidance/full-auto-tacan.toml, full-auto-mls.toml, glideslope-flare.toml) over the
# turbulence's seeds (default 1975-1990), the method of their `[tolerance] trajectory`
# (docs/harness.md, "Trajectory tolerances").
#
# For each scenario and seed: `SHARP compare --mode independent --configs fixed,float --json` on a
# copy of the scenario with that seed. The comparison judges the trajectories in the air, up to the
# first wheel contact of either flight (docs/harness.md). Printed (tab-separated): per scenario and
# seed the two forms' first wheel contact and main-wheel touchdown, and whether the touchdowns agree
# within the scenario's [tolerance] touchdown (the same landing); per scenario, seed and variable
#   scenario seed variable unit max_abs time_of_max_s judged_until_s same_landing
# then per scenario and variable the largest over the seeds of the same landing, its seed and time,
# how long before the end of the judged window it came, and the tolerance it gives: the largest plus
# a quarter, rounded up to two significant digits. A seed whose touchdowns part fails the
# verdict on them whatever its trajectories do: it is listed, not measured.
set -euo pipefail

if (($# != 1 && $# != 3)); then
  echo "usage: scripts/trajectory-tolerances.sh SHARP [FIRST_SEED LAST_SEED]" >&2
  exit 2
fi
sharp=$(realpath "$1")
first=${2:-1975}
last=${3:-1990}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rows=$work/rows.tsv
flights=$work/flights.tsv
: >"$rows"
: >"$flights"
for scenario in full-auto-tacan full-auto-mls glideslope-flare; do
  source=$root/examples/guidance/$scenario.toml
  grep -q '^seed = ' "$source" || { echo "$source: no 'seed = ' line" >&2; exit 1; }
  for ((seed = first; seed <= last; ++seed)); do
    copy=$work/$scenario-$seed.toml
    sed "s/^seed = .*/seed = $seed/" "$source" >"$copy"
    "$sharp" compare "$copy" --mode independent --configs fixed,float --json >"$work/out.json" || true
    jq -r --arg s "$scenario" --argjson seed "$seed" '
      (.touchdown_divergence | all(.pass)) as $same
      | .configs[] | [$s, $seed, .name, .touchdown.first_contact.gear // "none", .touchdown.first_contact.time_s // null,
                      .touchdown.time_s // null, .touchdown.x_ft // null, .touchdown.sink_rate_fps // null, $same] | @tsv' \
      "$work/out.json" >>"$flights"
    jq -r --arg s "$scenario" --argjson seed "$seed" '
      (.touchdown_divergence | all(.pass)) as $same
      | .trajectory_divergence[] | [$s, $seed, .name, .unit, .max_abs, .time_of_max_s, .judged_until_s, $same] | @tsv' \
      "$work/out.json" >>"$rows"
  done
done

printf 'scenario\tseed\tconfig\tfirst_gear\tfirst_contact_s\ttouchdown_s\ttouchdown_x_ft\tsink_fps\tsame_landing\n'
cat "$flights"
echo
printf 'scenario\tseed\tvariable\tunit\tmax_abs\ttime_of_max_s\tjudged_until_s\tsame_landing\n'
cat "$rows"
echo
printf 'scenario\tvariable\tunit\tlargest\tseed\tat_s\tbefore_end_s\ttolerance\n'
sort -t$'\t' -k1,1 -k3,3 -k5,5gr "$rows" | awk -F'\t' -v OFS='\t' '
  function up2(v,   e, m) { e = 10 ^ (int(log(v) / log(10) + 100) - 100 - 1); m = v / e; return (m == int(m) ? m : int(m) + 1) * e }
  $8 == "true" && !seen[$1 FS $3]++ {
    print $1, $3, $4, sprintf("%.4g", $5), $2, sprintf("%.2f", $6), sprintf("%.2f", $7 - $6), sprintf("%.4g", up2(1.25 * $5)) }'
