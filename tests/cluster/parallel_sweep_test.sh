#!/usr/bin/env bash
# scripts/parallel-sweep with 4 shards on this machine merges to exactly the unsharded
# sweep: the CSV and the JSON byte for byte, through parallel's local job slots and
# through its --sshlogin path (':' is this machine). Usage: parallel_sweep_test.sh SIDESTEP SOURCE_DIR
set -euo pipefail
export SIDESTEP=$1
source_dir=$2
spec=$source_dir/scenarios/sweep-paper.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$SIDESTEP" sweep "$spec" --runs 60 --seed 3 --threads 2 --csv "$work/whole.csv" --json "$work/whole.json" --quiet
for way in local ssh; do
  extra=()
  [ "$way" = ssh ] && extra=(--sshlogin 2/:)
  "$source_dir/scripts/parallel-sweep" "$spec" 4 "$work/$way" "${extra[@]}" --runs 60 --seed 3 2>"$work/$way.log"
  [ "$(ls "$work/$way"/shard-*-of-4.csv | wc -l)" = 4 ] || { echo "$way: expected 4 shard files"; exit 1; }
  # A shard is a part, not the whole: the test would pass trivially if every shard held every run.
  lines=$(wc -l <"$work/$way/shard-2-of-4.csv")
  [ "$lines" -lt 60 ] || { echo "$way: shard 2 has $lines lines, expected about 15 runs"; exit 1; }
  cmp "$work/whole.csv" "$work/$way/runs.csv"
  cmp "$work/whole.json" "$work/$way/sweep.json"
  echo "$way: 4 shards merged to the unsharded sweep, byte for byte"
done
