#!/usr/bin/env python3
"""Turn evolution bags into the paper's figures, a summary table and its statistics.

    report.py BAG [BAG ...] --out DIR [--video] [--no-pictures]

Each bag is one run (the evolver's record: /lamarck/run_info, /lamarck/individuals,
/lamarck/generations). Runs are grouped into systems by RunInfo.mode; several runs of one
system are its repetitions, and curves are averaged over them with 95% confidence intervals
(sample mean +- t * standard error, as in the paper; a system needs two or more runs for one).
Every caption says the runs behind its figure, and the page opens with what the bags can show
and the fitness scale. Writes into DIR:

    fitness_mean_max.png           population mean (line) and max (dots) fitness per generation
    newborn_fitness_before.png     newborn fitness before learning per generation (box plots)
    parents_vs_offspring.png       newborns after learning vs their parents, per generation
    learning_delta.png             fitness after - before of the newborns (and vs fixed bodies)
    inheritance_gain.png           the newborns' inheritance gain per generation (bags with twins)
    trajectories.png               paths of the best 20 robots of the last generation
    traits.png                     the eight morphological traits of the population per generation
    tree_distance_vs_fitness.png   newborns by tree edit distance to their fitter parent and fitness
    tree_distance_generations.png  mean tree edit distance of the newborns to their fitter parent
    diversity.png                  mean pairwise tree edit distance of the population per generation
    pca_traits.png                 PCA biplot of the traits of every individual
    best_robots.png                the best robots of each system, rendered by MuJoCo
    best_<system>.mp4              with --video: the best robot walking its recorded motion, with its
                                   path, the clock and its fitness
    summary.md, summary.json       the table, the findings (every test of the report, over runs)
                                   and everything the figures show
    index.html                     one page with all of it

A figure the data cannot support (e.g. no trajectories recorded) is skipped with a note.
Messages are decoded with the definitions stored in the bag, so the report does not need
lamarck_msgs to be built.

The work is done by the Python package lamarck_report (see its __init__).
"""

import sys

from lamarck_report.command import main

if __name__ == "__main__":
    sys.exit(main())
