set terminal pngcairo enhanced size 1200,520 font 'sans,10'
set output 'fig4_msd_vs_displacement.png.tmp'
set multiplot layout 1,2 title 'Fig. 4: stationary MSD against the mean displacement (mean flow profile removed)'
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel 'mean displacement [d]'
set ylabel 'MSD [d^2]'
set key top left
set title '(a) 16 d'
plot 'fig4_msd_vs_displacement.dat' index 0 using 1:2 with points pt 6 title 'x', '' index 0 using 1:3 with points pt 8 title 'z', 8.18733e-06*(x/0.0216324)**2 dt 2 lc black title 'slope 2', 8.18733e-06*(x/0.0216324) dt 3 lc black title 'slope 1'
set title '(b) 3.8 d'
plot 'fig4_msd_vs_displacement.dat' index 1 using 1:2 with points pt 6 title 'x', '' index 1 using 1:3 with points pt 8 title 'z', 2.15122e-05*(x/0.00947403)**2 dt 2 lc black title 'slope 2', 2.15122e-05*(x/0.00947403) dt 3 lc black title 'slope 1'
unset multiplot
unset output
