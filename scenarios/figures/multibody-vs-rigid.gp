# scenarios/figures/multibody-vs-rigid.gp: the plot of multibody-vs-rigid.sh (`dir`: its run
# folders rigid-F and multibody-F, F in 2 6 15 N; columns contact_yaw (rad), force_lateral (N)).
set datafile separator ','
set terminal pngcairo size 1000,720 noenhanced font 'sans,11'
set multiplot layout 2,1 title 'Contact-yaw step of 0.08 rad at 0.4 s, report gains: rigid (the report model, dashed) vs multibody (exact, solid)'
set key outside right
set grid
set ylabel 'contact yaw (rad)'
colors = "#1b9e77 #d95f02 #7570b3"
plot for [i=1:3] sprintf('%s/multibody-%s/timeseries.csv', dir, word("2 6 15", i)) using 't' : 'contact_yaw' with lines lw 2 lc rgb word(colors, i) title sprintf('multibody %s N', word("2 6 15", i)), \
     for [i=1:3] sprintf('%s/rigid-%s/timeseries.csv', dir, word("2 6 15", i)) using 't' : 'contact_yaw' with lines dt 2 lw 2 lc rgb word(colors, i) title sprintf('rigid %s N', word("2 6 15", i))
set ylabel 'lateral force on the wall (N)'
set xlabel 'time (s)'
plot for [i=1:3] sprintf('%s/multibody-%s/timeseries.csv', dir, word("2 6 15", i)) using 't' : 'force_lateral' with lines lw 2 lc rgb word(colors, i) title sprintf('multibody %s N', word("2 6 15", i)), \
     for [i=1:3] sprintf('%s/rigid-%s/timeseries.csv', dir, word("2 6 15", i)) using 't' : 'force_lateral' with lines dt 2 lw 2 lc rgb word(colors, i) title sprintf('rigid %s N', word("2 6 15", i))
unset multiplot
