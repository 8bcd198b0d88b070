set terminal pngcairo noenhanced size 900,406 font 'sans,10'
set output 'figures_chart.png.tmp'
set title 'simulated against published: error of each figure'
set xrange [-100:100]
set yrange [10.7:-0.7]
set xlabel 'error (%), clipped at 100'
set grid xtics
set xtics 25
set bmargin 7
set object 1 rect from -15,graph 0 to 15,graph 1 fc rgb '#e3f1e3' fs solid 1.0 noborder behind
set style fill solid 0.9 noborder
set key at screen 0.5,0.03 center bottom horizontal maxrows 2
plot 'figures_chart.dat' using ($3/2):1:(abs($3)/2):(0.35):5:ytic(2) with boxxyerror lc rgb variable notitle, '' using ($3 >= 0 ? $3 + 12 : $3 - 12):1:4 with labels notitle, NaN with boxes lc rgb '#1f77b4' title 'predicted', NaN with boxes lc rgb '#a6c8e8' title 'derived (from the others)', NaN with boxes lc rgb '#999999' title 'calibrated (fitted to it)', NaN with boxes lc rgb '#e3f1e3' title 'within 15 %'
