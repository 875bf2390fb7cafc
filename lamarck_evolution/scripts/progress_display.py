#!/usr/bin/env python3
"""A one-line progress display of a running evolution: follows the evolver's progress topic
(lamarck_msgs/Progress) and, on a terminal, redraws one line in place (generation, newborns
learned, time left in the generation and the run, best fitness, evaluations per second). The
time left counts down between messages. When stdout is not a terminal it prints a plain line at
most every --interval seconds (0: nothing).

    progress_display.py [TOPIC] [--interval S]      e.g. progress_display.py /lamarckian_1/progress

It waits for the ROS master to come up, so it may be started before roslaunch. It only reads.
"""
import argparse
import shutil
import sys
import threading
import time

# Seconds between two redraws of the terminal line, so that the countdown moves.
REDRAW_SECONDS = 1.0
# Seconds between two looks for the ROS master while it is not up.
MASTER_POLL_SECONDS = 0.5
# Default seconds between plain lines when stdout is not a terminal (as the evolver's lines).
DEFAULT_PLAIN_INTERVAL = 30.0
CLEAR_LINE = "\r\033[K"


def format_duration(seconds):
    """A duration for people, as the evolver's log lines write it; "unknown" when negative."""
    if seconds is None or seconds != seconds or seconds < 0 or seconds == float("inf"):
        return "unknown"
    s = int(seconds + 0.5)
    if s < 60:
        return "%d s" % s
    if s < 3600:
        return "%d min %02d s" % (s // 60, s % 60)
    if s < 86400:
        return "%d h %02d min" % (s // 3600, s % 3600 // 60)
    return "%d d %02d h" % (s // 86400, s % 86400 // 3600)


def counted_down(eta, since):
    """An estimate of time left, `since` seconds after it was made (unknown stays unknown)."""
    return eta if eta < 0 else max(0.0, eta - since)


def format_line(msg, since=0.0):
    """The display line for one Progress message received `since` seconds ago; the most important
    first, as a narrow terminal cuts the end. Generations are counted from 1, as in the evolver's
    lines: "generation 4 of 30" is the one of index 3."""
    if getattr(msg, "finished", False):
        return "run complete: %d generations | best %.4f | %s" % (msg.generations, msg.best_fitness, msg.mode)
    return "generation %d of %d | %d/%d learned | left: %s (gen), %s (run) | best %.4f | %.1f evals/s | %s" % (
        msg.generation + 1, msg.generations, msg.individuals_done, msg.individuals_total,
        format_duration(counted_down(msg.eta_generation_seconds, since)),
        format_duration(counted_down(msg.eta_seconds, since)), msg.best_fitness, msg.evaluations_per_second,
        msg.mode)


def fit(line, width):
    """The line cut to the terminal's width, so that it never wraps (a wrapped line cannot be redrawn)."""
    return line if len(line) < width else line[:max(0, width - 4)] + "..."


class Display:
    """What is drawn, and when; `clock` gives seconds (time.monotonic, or a test's)."""

    def __init__(self, topic, tty, interval, out=sys.stdout, clock=time.monotonic, width=None):
        self.topic = topic
        self.tty = tty
        self.interval = interval
        self.out = out
        self.clock = clock
        self.width = width  # None: the terminal's
        self.lock = threading.Lock()
        self.latest = None
        self.received = 0.0
        self.last_plain = None
        self.finished = False  # the run's last message came: the display ends

    def on_progress(self, msg):
        with self.lock:
            self.latest = msg
            self.received = self.clock()
            self.finished = bool(getattr(msg, "finished", False))
            if self.finished:
                self.last_plain = None  # the last line is always written
        self.draw()

    def draw(self):
        with self.lock:
            now = self.clock()
            if self.tty:
                line = (format_line(self.latest, now - self.received) if self.latest is not None
                        else "waiting for progress on %s" % self.topic)
                self.out.write(CLEAR_LINE + fit(line, self.width or shutil.get_terminal_size().columns))
            elif (self.latest is not None and self.interval > 0 and
                  (self.last_plain is None or now - self.last_plain >= self.interval)):
                self.out.write(format_line(self.latest, now - self.received) + "\n")
                self.last_plain = now
            else:
                return
            self.out.flush()


def wait_for_master():
    """Waits for the ROS master quietly (rospy would warn about it again and again)."""
    import rosgraph
    while not rosgraph.is_master_online():
        time.sleep(MASTER_POLL_SECONDS)


def main(argv=None):
    import rospy
    from lamarck_msgs.msg import Progress

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("topic", nargs="?", default="progress",
                        help="the evolver's progress topic, e.g. /lamarckian_1/progress (default: progress, "
                             "in this node's namespace)")
    parser.add_argument("--interval", type=float, default=DEFAULT_PLAIN_INTERVAL,
                        help="seconds between plain lines when stdout is not a terminal; 0: none (default %(default)s)")
    args = parser.parse_args(rospy.myargv(argv if argv is not None else sys.argv)[1:])
    try:
        wait_for_master()
    except KeyboardInterrupt:
        return 0
    rospy.init_node("progress_display", anonymous=True)
    display = Display(rospy.resolve_name(args.topic), sys.stdout.isatty(), args.interval)
    rospy.Subscriber(args.topic, Progress, display.on_progress, queue_size=1)
    period = REDRAW_SECONDS if display.tty else max(REDRAW_SECONDS, args.interval)
    while not rospy.is_shutdown() and not display.finished:
        display.draw()
        try:
            rospy.sleep(period)
        except rospy.ROSInterruptException:
            break
    if display.tty:
        sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
