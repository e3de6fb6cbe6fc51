# Sourced by the bench scripts: the timings `shaderbake render` prints, and their medians.

# median: the median of the numbers on standard input (whitespace- or line-separated).
median() { tr -s ' \t' '\n' | grep . | sort -n | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

# timed_render TOOL RENDER-ARGS...: runs `TOOL render RENDER-ARGS...` and prints
# "COMPILE_LINK FIRST_FRAME FRAME" in ms (FRAME empty without --frames, all three empty when
# the render failed).
timed_render() {
  local tool=$1 line
  shift
  line=$("$tool" render "$@" 2>&1 | grep 'first frame' || true)
  echo "$(sed -n 's/.*compile+link \([0-9.]*\) ms.*/\1/p' <<<"$line")" \
    "$(sed -n 's/.*first frame \([0-9.]*\) ms.*/\1/p' <<<"$line")" \
    "$(sed -n 's/.*, frame \([0-9.]*\) ms.*/\1/p' <<<"$line")"
}

# timed_medians REPS TOOL RENDER-ARGS...: timed_render REPS times in a row (fresh processes), and
# the median of each of its three columns.
timed_medians() {
  local reps=$1 cl="" ff="" fr="" c f r
  shift
  for _ in $(seq 1 "$reps"); do
    read -r c f r < <(timed_render "$@")
    cl+="$c " ff+="$f " fr+="$r "
  done
  echo "$(median <<<"$cl") $(median <<<"$ff") $(median <<<"$fr")"
}
