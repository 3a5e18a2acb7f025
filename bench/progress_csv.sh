# progress.csv columns by name, for the bench scripts (source it).
# csv_last FILE COLUMN: the column in the last row.
# csv_mean FILE COLUMN [SKIP] [FORMAT]: its mean over the rows after the first
#   SKIP (default 0; e.g. 1 leaves out the start-up iteration), printf FORMAT
#   (default %.2f); "nan" without rows or without that column.
csv_last() {
  awk -F, -v col="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
                       c { v = $c } END { print v }' "$1"
}
csv_mean() {
  awk -F, -v col="$2" -v skip="${3:-0}" -v fmt="${4:-%.2f}" \
    'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
     NR - 1 > skip && c { s += $c; n++ } END { if (n) printf fmt, s / n; else print "nan" }' "$1"
}
