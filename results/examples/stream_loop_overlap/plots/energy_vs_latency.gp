set terminal pngcairo noenhanced size 960,640 font 'sans,11'
set output 'energy_vs_latency.png.tmp'
set title "stream_loop_overlap: energy against latency"
set xlabel "figures.iteration_us (us)"
set ylabel "energy (J, board power x latency)"
set grid
set key top right
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot 'energy_vs_latency.dat' using 1:2 with points pt 7 ps 1.4 title 'points', 'energy_vs_latency.front.dat' using 1:2 with lines lw 2 title 'Pareto front', 'energy_vs_latency.dat' using 1:2:3 with labels offset 1.2,0.8 notitle
