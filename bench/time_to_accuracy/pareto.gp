# Error vs cost of every run (faint points) and each method's Pareto front (lines), log-log.
# gnuplot -e "runs='runs_shear.csv'; front='pareto_shear.csv'; out='pareto_shear.png'; name='shear U = 4, Pe = 1'" pareto.gp
# CSV columns: method,N,H,neighbours,dt,integrator,init,wall_s,cpu_s,uu_error_rms,status,pilot,kernel,width,steps
# (sph-rx: an (N, 2N) pair's Richardson extrapolation, cost both runs; sph-rx3 and sph-rxlog:
# (N, 2N, 4N) in a/N + b/N² and in (a + b ln N)/N, cost the three; sph-all: SPH's front over all
# its forms; spectral: N holds L)
set datafile separator ','
set terminal pngcairo size 900,700 font ',11'
set output out
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel "wall seconds (2 threads)"
set ylabel 'RMS_t ||<uu> - <uu>_{oracle}||_F'
set title name.' : time to accuracy against the spectral oracle'
# The SPH and BD errors lie in 1e-5 … 0.5 (tumbling shear the largest); the spectral reference
# reaches 1e-6 … 1e-14 in under 0.1 s, mostly below the plotted range (its points are in the CSV).
set yrange [1e-5:5e-1]
set key outside below maxrows 3
set grid
# The error levels of the docs' table.
set arrow 1 from graph 0, first 1e-2 to graph 1, first 1e-2 nohead dashtype 2 linecolor rgb 'gray40'
set arrow 2 from graph 0, first 3e-3 to graph 1, first 3e-3 nohead dashtype 2 linecolor rgb 'gray40'
set arrow 3 from graph 0, first 1e-3 to graph 1, first 1e-3 nohead dashtype 2 linecolor rgb 'gray40'
set arrow 4 from graph 0, first 3e-4 to graph 1, first 3e-4 nohead dashtype 2 linecolor rgb 'gray40'
sel(m, v) = (strcol(1) eq m && strcol(11) eq 'ok') ? v : NaN
plot runs  using (sel('sph', $8)):10 skip 1 with points pt 7 ps 0.6 lc rgb '#9ecae1' title 'SPH runs', \
     runs  using (sel('sph-rx', $8)):10 skip 1 with points pt 9 ps 0.8 lc rgb '#a1d99b' title 'SPH (N, 2N) extrapolated', \
     runs  using (sel('sph-rx3', $8)):10 skip 1 with points pt 11 ps 0.8 lc rgb '#bcbddc' title 'SPH (N, 2N, 4N) in 1/N, 1/N^2', \
     runs  using (sel('sph-rxlog', $8)):10 skip 1 with points pt 10 ps 0.8 lc rgb '#fa9fb5' title 'SPH (N, 2N, 4N) in (a + b ln N)/N', \
     runs  using (sel('bd', $8)):10 skip 1 with points pt 5 ps 0.6 lc rgb '#fdae6b' title 'BD runs', \
     front using (sel('sph', $8)):10 skip 1 with lines lw 1 dt 2 lc rgb '#08519c' title 'SPH single runs: front', \
     front using (sel('sph-all', $8)):10 skip 1 with linespoints pt 7 lw 2 lc rgb '#006d2c' title 'SPH front (single, pairs, triples)', \
     front using (sel('bd', $8)):10 skip 1 with linespoints pt 5 lw 2 lc rgb '#d94801' title 'BD Pareto front', \
     runs  using (sel('spectral', $8)):10 skip 1 with linespoints pt 13 lw 1 lc rgb '#6a51a3' title 'spectral, coarse L (reference)'
