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
