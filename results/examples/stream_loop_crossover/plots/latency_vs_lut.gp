set terminal pngcairo noenhanced size 960,640 font 'sans,11'
set output 'latency_vs_lut.png.tmp'
set title "stream_loop_crossover: latency against LUTs"
set xlabel "LUTs (yosys synth_xilinx)"
set ylabel "figures.iteration_us (us)"
set grid
set key top right
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot 'latency_vs_lut.dat' using 1:2 with points pt 7 ps 1.4 title 'points', 'latency_vs_lut.front.dat' using 1:2 with lines lw 2 title 'Pareto front', 'latency_vs_lut.dat' using 1:2:3 with labels offset 1.2,0.8 notitle
