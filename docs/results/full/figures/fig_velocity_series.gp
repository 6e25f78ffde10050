set terminal pngcairo enhanced size 800,500 font 'sans,10'
set output 'fig_velocity_series.png.tmp'
set xlabel 't since opening [tau]'
set ylabel 'mean downward speed in the window [d/tau]'
set key top left
set title 'Mean velocity of the tracked grains (claim 13); arrows: t_{stat}'
set arrow 1 from 9.75, graph 0 to 9.75, graph 0.15 lc 1
set arrow 2 from 8.8, graph 0 to 8.8, graph 0.15 lc 2
set arrow 3 from 12.6, graph 0 to 12.6, graph 0.15 lc 3
plot 'fig_velocity_series.dat' index 0 using 1:2 with linespoints lc 1 title '3.8 d', 'fig_velocity_series.dat' index 1 using 1:2 with linespoints lc 2 title '11 d', 'fig_velocity_series.dat' index 2 using 1:2 with linespoints lc 3 title '16 d'
unset output
