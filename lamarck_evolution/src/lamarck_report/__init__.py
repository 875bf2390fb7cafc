"""The evolution report (scripts/report.py is its command), in modules:

    plotting    matplotlib drawing into files (the backend, chosen once)
    runs        reading bags into Run, Robot and GenerationRecord; ReportError, Notes
    motions     the recorded motions (25 Hz states) of chosen individuals, read from a bag
    stats       confidence intervals, the systems and their per-generation rows, efficiency,
                each system's summary (no test: the findings make every test of the report)
    captions    what a caption says of its figure: the runs, the bands drawn, coinciding curves
    scale       the fitness scale of a run's task, in metres
    figures     the fitness, newborn, parents, learning delta and trajectory figures
    morphology  traits, tree edit distance, diversity and PCA figures
    pictures    the best robots rendered by MuJoCo
    video       the videos of the best robots walking their recorded motions
    robot_files robot files from recorded bodies (also used by export_robot)
    findings    the paper's findings checked one by one, over runs (its rows)
    endpoints   one value per run for each finding
    inference   the tests, intervals and effect sizes (pure functions: scipy, statsmodels)
    power       the runs per system that would resolve a finding
    verdicts    Holm within the primary and secondary families, the verdicts
    findings_text  the findings table, its method text and the bodies-at-birth table as text
    inheritance the bodies at birth: the newborn and its brain parent, the gain by body
    gain_figure the inheritance gain by generation
    overview    the box "What this shows", and the findings as the pages show them
    page        the tables, findings and method text; summary.md and index.html
    command     make_report and main (the command line)
"""
