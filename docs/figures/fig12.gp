set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig12.png'
set datafile separator ','
set title 'Fig. 12: high-Pe shear (U = 8, Pe = 100, Dt = 0.025)'
set xlabel 't  (D_r t)'
set ylabel '<uu>_{xx}'
set grid
set key box opaque
set key right top
plot 'fig12.csv' skip 1 using 1:7 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle'
