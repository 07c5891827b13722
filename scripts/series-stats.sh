# Sourced by the cross-check scripts (not run on its own).
# mean, standard deviation and block standard error of a column (found by name) of a series,
# samples with time > TRANSIENT
series_stats() { # file column
  awk -v col="$2" -v tmin="$TRANSIENT" -v nb="$BLOCKS" '
    /^#/ { header = $0; next }
    !c { n = split(substr(header, 2), names); for (k = 1; k <= n; ++k) { if (names[k] == col) c = k; if (names[k] == "time") tc = k }
         if (!c) { print "no column " col > "/dev/stderr"; exit 1 } }
    $tc > tmin { v[++m] = $c }
    END { for (k = 1; k <= m; ++k) s += v[k]; mean = s / m
          for (k = 1; k <= m; ++k) ss += (v[k] - mean)^2; sd = sqrt(ss / (m - 1))
          b = int(m / nb); for (j = 0; j < nb; ++j) { bs = 0; for (k = j*b + 1; k <= (j+1)*b; ++k) bs += v[k]; bm[j] = bs / b }
          for (j = 0; j < nb; ++j) bss += (bm[j] - mean)^2
          printf "%.3f %.3f %.3f\n", mean, sd, sqrt(bss / (nb - 1) / nb) }' "$1"
}
