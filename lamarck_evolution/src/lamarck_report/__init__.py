"""The evolution report (scripts/report.py is its command), in modules:

    plotting    matplotlib drawing into files (the backend, chosen once)

    runs        reading bags into Run, Robot and GenerationRecord; ReportError, Notes
    stats       confidence intervals, the systems and their per-generation rows, the tests,
                efficiency, learning delta, each system's summary
    figures     the fitness, newborn, parents, learning delta and trajectory figures
    morphology  traits, tree edit distance, diversity and PCA figures, the trait tests
    pictures    the best robots rendered by MuJoCo, and the videos
    robot_files robot files from recorded bodies (also used by export_robot)
    page        the tables, findings and method text; summary.md and index.html
    command     make_report and main (the command line)
"""
