# Measured by hand-run `kinsph compare` (docs/reproduction.md, the Fig. 11 drift runs), not by
# `reproduce all`: these runs take up to 47 minutes each.
set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig11_drift.png'
set datafile separator ','
set title 'Fig. 11 case (U = 8, Pe = 21, RK4): wagging-period error against H and K = N H^2'
set xlabel 'H'
set ylabel 'period error against the oracle (%)'
set grid
set key box opaque left top
set xrange [0:0.4]
set yrange [-0.8:1.7]
b(h) = -16.8*h**2 + 119*h**4
plot 'fig11_drift.csv' skip 1 using ($2==72 ? $1 : 1/0):5 with points pt 9 ps 1.5 lc rgb '#9467bd' title 'K ≈ 72', \
     'fig11_drift.csv' skip 1 using ($2==144 ? $1 : 1/0):5 with points pt 7 ps 1.5 lc rgb '#2ca02c' title 'K ≈ 144', \
     'fig11_drift.csv' skip 1 using ($2==289 ? $1 : 1/0):5 with points pt 5 ps 1.5 lc rgb '#1f77b4' title 'K ≈ 289', \
     'fig11_drift.csv' skip 1 using ($2==577 ? $1 : 1/0):5 with points pt 13 ps 1.5 lc rgb '#d62728' title 'K ≈ 577', \
     b(x) with lines lw 2 lc rgb '#000000' title 'b(H) = -16.8 H^2 + 119 H^4 (fit, K → ∞)', \
     b(x) + 0.27 with lines lw 1 dt 2 lc rgb '#2ca02c' title 'b(H) + e(144), e = 0.27 %', \
     b(x) + 0.054 with lines lw 1 dt 2 lc rgb '#1f77b4' title 'b(H) + e(289), e = 0.054 %', \
     0 with lines lw 1 lc rgb '#888888' notitle
