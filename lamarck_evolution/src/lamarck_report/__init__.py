"""The evolution report (scripts/report.py is its command), in modules:

    plotting    matplotlib drawing into files (the backend, chosen once)
    runs        reading bags into Run, Robot and GenerationRecord; ReportError, Notes
    motions     the recorded motions (25 Hz states) of chosen individuals, read from a bag
    stats       confidence intervals, the systems and their per-generation rows, the tests,
                efficiency, learning delta, each system's summary
    captions    what a caption says of its figure: the runs, the bands drawn, coinciding curves
    scale       the fitness scale of a run's task, in metres
    figures     the fitness, newborn, parents, learning delta and trajectory figures
    morphology  traits, tree edit distance, diversity and PCA figures, the trait tests
    pictures    the best robots rendered by MuJoCo
    video       the videos of the best robots walking their recorded motions
    robot_files robot files from recorded bodies (also used by export_robot)
    findings    the paper's findings checked one by one
    overview    the box "What this shows", and the findings as the pages show them
    page        the tables, findings and method text; summary.md and index.html
    command     make_report and main (the command line)
"""
