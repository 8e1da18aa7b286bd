set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig11_converged.png'
set datafile separator ','
set title 'Fig. 11 case: Wendland, Bingham pilot, 100 neighbours, RK4, runs extrapolated in N (U = 8, Pe = 21)'
set xlabel 't  (D_r t)'
set ylabel '<uu>_{xx}'
set grid
set key box opaque
set key right top
plot 'fig11_converged.csv' skip 1 using 1:2 with lines lw 2 dt 1 lc rgb '#8c564b' title 'SPH, N = 2000', \
     'fig11_converged.csv' skip 1 using 1:4 with lines lw 2 dt 3 lc rgb '#ff7f0e' title 'SPH, N = 8000', \
     'fig11_converged.csv' skip 1 using 1:5 with lines lw 2 dt 2 lc rgb '#d62728' title 'pair (4000, 8000) extrapolated in 1/N', \
     'fig11_converged.csv' skip 1 using 1:6 with lines lw 2 dt 1 lc rgb '#1f77b4' title '(2000, 4000, 8000) extrapolated, (a + b ln N)/N', \
     'fig11_converged.csv' skip 1 using 1:7 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle'
