set terminal pngcairo enhanced size 1200,520 font 'sans,10'
set output 'fig6_early_msd.png.tmp'
set multiplot layout 1,2 title 'Fig. 6: MSD from the opening (early discharge)'
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel 't [tau]'
set ylabel 'MSD [d^2]'
set key top left
set title '(a) horizontal'
plot 'fig6_early_msd.dat' index 0 using 1:2 with linespoints title '3.8 d', 'fig6_early_msd.dat' index 1 using 1:2 with linespoints title '11 d', 'fig6_early_msd.dat' index 2 using 1:2 with linespoints title '16 d', 5.4696e-08*(x/0.09)**(4./3) dt 2 lc black title 't^{4/3}'
set title '(b) vertical'
plot 'fig6_early_msd.dat' index 0 using 1:3 with linespoints title '3.8 d', 'fig6_early_msd.dat' index 1 using 1:3 with linespoints title '11 d', 'fig6_early_msd.dat' index 2 using 1:3 with linespoints title '16 d', 5.4696e-08*(x/0.09)**(4./3) dt 2 lc black title 't^{4/3}'
unset multiplot
unset output
