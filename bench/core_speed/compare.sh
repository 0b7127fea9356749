#!/usr/bin/env bash
# core_speed's driver: runs every case of core_speed_stock and core_speed_cosim
# on both firmware round-robin, ROUNDS times, one process per run, and prints
# one table of emulated MHz per case (simulated CPU cycles / process CPU
# seconds), its multiple of real time (16 MHz) and its ratio to stock simavr
# 1.6 bare.
# Interleaved because the machine is shared: the speed of one case moves by
# tens of percent, and by up to 2x, with the other processes' load, over
# seconds. So each round runs every case once (in a rotated order: no case
# always runs first), a ratio is taken within each round, where the cases ran
# close together in time, and the table gives medians over the rounds: the
# best of each case alone would pair one case's lucky round with another's
# loaded one.
#   cmake --build build --target core_speed
#   bash compare.sh STOCK_EXE COSIM_EXE PAPER_ELF BUSY_ELF   (ROUNDS=, PAPER_S=, BUSY_S= override)
set -euo pipefail
(( $# == 4 )) || { echo "usage: $0 STOCK_EXE COSIM_EXE PAPER_ELF BUSY_ELF" >&2; exit 2; }
stock_exe=$1 cosim_exe=$2 paper_elf=$3 busy_elf=$4
rounds=${ROUNDS:-21}  # short runs, many rounds: a ratio pairs runs close in time
paper_s=${PAPER_S:-3}  # the release scenario: held, let go at 2 s, balancing
busy_s=${BUSY_S:-2}

firmware=(paper busy_sketch)
declare -A elf=([paper]=$paper_elf [busy_sketch]=$busy_elf)
declare -A seconds=([paper]=$paper_s [busy_sketch]=$busy_s)
declare -A scenario=([paper]=release [busy_sketch]=plain)
cases=(stock_bare reference_bare fast_bare cosim_reference cosim_fast)
declare -A label=([stock_bare]="stock 1.6 bare" [reference_bare]="reference bare" [fast_bare]="fast bare"
                  [cosim_reference]="full cosim reference" [cosim_fast]="full cosim fast")
declare -A runs=()  # "firmware case" -> its MHz in round order, space separated

run_case() {  # firmware case: runs it once, appends its MHz to runs
  local fw=$1 c=$2 exe=$cosim_exe out line
  [[ $c == stock_bare ]] && exe=$stock_exe
  out=$("$exe" --case "$c" --firmware "${elf[$fw]}" --seconds "${seconds[$fw]}" --scenario "${scenario[$fw]}" 2>&1) ||
    { echo "core_speed: $c on $fw failed:"; echo "$out"; exit 1; }
  line=$(grep '^core_speed ' <<<"$out" | tail -1)
  [[ -n $line ]] || { echo "core_speed: $c on $fw printed no result:"; echo "$out"; exit 1; }
  # A run that stopped early was timed on less work than the others. (The
  # paper firmware's release scenario ends "fell": it falls at about 8 s and
  # runs on to the end.)
  awk -v s="${seconds[$fw]}" '{ for (i = 1; i <= NF; ++i) if ($i ~ /^simulated_cycles=/) c = substr($i, 18) }
       END { exit !(c + 0 >= s * 16e6 - 0.5) }' <<<"$line" ||
    echo "core_speed: warning: $c on $fw stopped early: $line"
  runs["$fw $c"]+="$(sed -E 's/.* mhz=([0-9.]+).*/\1/' <<<"$line") "
}

echo "core_speed: $rounds rounds; paper firmware ${paper_s} simulated s (release scenario), busy sketch ${busy_s} s (plain)"
for ((r = 0; r < rounds; ++r)); do
  for fw in "${firmware[@]}"; do
    for ((i = 0; i < ${#cases[@]}; ++i)); do
      run_case "$fw" "${cases[(i + r) % ${#cases[@]}]}"
    done
  done
  echo "core_speed: round $((r + 1))/$rounds done"
done

median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
best() { tr ' ' '\n' <<<"${runs["$1 $2"]}" | sort -g | tail -1; }
median_mhz() { median <<<"${runs["$1 $2"]}"; }
# firmware case base: that round's case MHz / base MHz, one per round
round_ratios() { paste -d' ' <(tr ' ' '\n' <<<"${runs["$1 $2"]}" | grep .) <(tr ' ' '\n' <<<"${runs["$1 $3"]}" | grep .) |
                 awk '{ printf "%.4f ", $1 / $2 }'; }
median_ratio() { round_ratios "$@" | median; }
range() { round_ratios "$@" | tr ' ' '\n' | grep . | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.2f..%.2f", lo, hi }'; }

echo
printf '%-12s %-21s %11s %11s %11s %9s\n' firmware case "median MHz" "x realtime" "/ stock" "best MHz"
for fw in "${firmware[@]}"; do
  for c in "${cases[@]}"; do
    mhz=$(median_mhz "$fw" "$c")
    printf '%-12s %-21s %11.1f %11.2f %11.2f %9.1f\n' "$fw" "${label[$c]}" "$mhz" \
      "$(awk -v m="$mhz" 'BEGIN { print m / 16 }')" "$(median_ratio "$fw" "$c" stock_bare)" "$(best "$fw" "$c")"
  done
done
echo "(MHz: median of $rounds rounds; / stock: median of the $rounds rounds' own ratios; x realtime: median MHz / 16)"
echo
for fw in "${firmware[@]}"; do
  printf 'core_speed %s: full cosim fast / stock bare = %.2f (rounds %s; target >= 5)\n' "$fw" \
    "$(median_ratio "$fw" cosim_fast stock_bare)" "$(range "$fw" cosim_fast stock_bare)"
  printf 'core_speed %s: fast bare / reference bare = %.2f (rounds %s)\n' "$fw" \
    "$(median_ratio "$fw" fast_bare reference_bare)" "$(range "$fw" fast_bare reference_bare)"
done
# simavr's interpreter with nothing attached is not what this work changed: how fast the machine was
printf 'core_speed machine state: reference bare %.1f MHz on paper, %.1f MHz on busy_sketch (median of %d rounds)\n' \
  "$(median_mhz paper reference_bare)" "$(median_mhz busy_sketch reference_bare)" "$rounds"
