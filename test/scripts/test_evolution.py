#!/usr/bin/env python3
"""rostest: tiny evolution runs of every system through the real nodes, recorded to bags:
every individual and generation is in the bag; the same seed gives the same run (also with
another number of sim threads), another seed another run; a run killed mid-generation and
resumed ends as an unbroken run; the progress messages the runs publish are consistent; every
learned newborn after the initial generation has its inheritance twin, exact where its body is
its brain parent's, reproduced by `evaluate`, and a run without twins is the same run."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
from lamarck_msgs.msg import EvaluationCount, Progress

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import essence, merged_config  # noqa: E402

INDIVIDUALS = "/lamarck/individuals"
# Where the evolvers started by this test publish their progress (rosrun, no namespace).
PROGRESS = "/progress"
GENERATIONS = "/lamarck/generations"


def read_bag(path):
    individuals, generations, info = {}, {}, None
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/lamarck/run_info", INDIVIDUALS, GENERATIONS]):
            if topic == INDIVIDUALS:
                individuals.setdefault(msg.id, msg)
            elif topic == GENERATIONS:
                generations.setdefault(msg.index, msg)
            else:
                info = msg
    return info, individuals, generations


class EvolutionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_evolution")
        for name in ("/a/learn", "/b/learn"):
            rospy.wait_for_service(name, timeout=60.0)
        cls.config = rospy.get_param("~config")
        cls.settings = merged_config(cls.config)["evolution"]
        cls.dir = tempfile.mkdtemp(prefix="lamarck_evolution_test_")
        cls.runs = {}
        cls.bags = {}
        # Every progress message of every run this test starts (the topic is not in the bags).
        cls.progress = []
        cls.progress_subscriber = rospy.Subscriber(PROGRESS, Progress, cls.progress.append, queue_size=100)
        # What learner /a says its sim server evaluated for it (its evaluations_done topic).
        cls.counts = []
        cls.count_subscriber = rospy.Subscriber("/a/evaluations_done", EvaluationCount, cls.counts.append,
                                                queue_size=100)

    def evolver(self, mode, seed, bag, learner="/a/learn", extra=()):
        name = "evolver_%s_%d_%d" % (mode, seed, int(time.time() * 1000) % 100000)
        return subprocess.Popen(
            ["rosrun", "lamarck_evolution", "evolver", "__name:=" + name, "_config:=" + self.config,
             "_mode:=" + mode, "_seed:=%d" % seed, "_bag:=" + bag, "_learners:=" + learner, *extra],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)

    def run_to_end(self, mode, seed, learner="/a/learn", tag=""):
        key = (mode, seed, learner)
        if key in self.runs:
            return self.runs[key]
        bag = os.path.join(self.dir, "%s_%d%s_%s.bag" % (mode, seed, tag, learner.strip("/").replace("/", "_")))
        process = self.evolver(mode, seed, bag, learner)
        _, err = process.communicate(timeout=900)
        self.assertEqual(process.returncode, 0, err.decode()[-2000:])
        self.runs[key] = read_bag(bag)
        self.bags[key] = bag
        return self.runs[key]

    def expected_counts(self):
        s = self.settings
        return s["population"] + (s["generations"] - 1) * s["offspring"], s["generations"]

    def check_complete(self, mode, run):
        info, individuals, generations = run
        count, generation_count = self.expected_counts()
        self.assertEqual(info.mode, mode)
        self.assertEqual(sorted(individuals), list(range(count)))
        self.assertEqual(sorted(generations), list(range(generation_count)))
        for individual in individuals.values():
            self.assertGreater(len(individual.body.modules), 0)
            # G x G cells of 14 genes, the core's cell included.
            self.assertEqual(len(individual.brain_genotype), individual.brain_grid_size ** 2 * 14)
            if individual.was_learned:
                self.assertGreater(individual.evaluations, 0)
                self.assertGreaterEqual(individual.fitness_after, individual.fitness_before)
                self.assertGreater(len(individual.trajectory.core), 0)
            else:
                self.assertEqual(individual.fitness_after, 0.0)
        last = generations[generation_count - 1]
        self.assertEqual(len(last.population), self.settings["population"])
        self.assertEqual(last.best_fitness, max(individuals[i].fitness_after for i in last.population))
        for generation in generations.values():
            for i in generation.offspring:
                self.assertEqual(individuals[i].generation, generation.index)
        for individual in individuals.values():
            for parent in individual.parent_ids:
                self.assertLess(individuals[parent].generation, individual.generation)
            # The body's measures travel with it.
            self.assertEqual(individual.traits.size, len(individual.body.modules))
            self.assertEqual(individual.tree_distance_to_parent < 0, individual.generation == 0)
        for generation in generations.values():
            self.assertGreaterEqual(generation.diversity, 0.0)
            sizes = [len(individuals[i].body.modules) for i in generation.population]
            self.assertAlmostEqual(generation.mean_traits.size, sum(sizes) / len(sizes))

    def test_systems_end_to_end(self):
        for mode in ("lamarckian", "darwinian", "fixed_body_lamarckian", "fixed_body_darwinian"):
            self.check_complete(mode, self.run_to_end(mode, 1))

    def test_fixed_body_controls_keep_the_main_runs_initial_bodies(self):
        def body(individual):
            return tuple((m.type, m.rotation, m.parent, m.slot) for m in individual.body.modules)

        _, main, main_generations = self.run_to_end("lamarckian", 1)
        initial = sorted(body(main[i]) for i in main_generations[0].population)
        for mode in ("fixed_body_lamarckian", "fixed_body_darwinian"):
            _, individuals, generations = self.run_to_end(mode, 1)
            # The same initial population as the Lamarckian run with this seed ...
            self.assertEqual(sorted(body(individuals[i]) for i in generations[0].population), initial)
            for i in generations[0].population:
                # Same body, brain and learning seed: the same learning as the main run's.
                self.assertEqual(tuple(individuals[i].inherited.weights), tuple(main[i].inherited.weights))
                self.assertEqual(individuals[i].fitness_after, main[i].fitness_after)
            # ... and in every generation exactly those bodies, once each.
            for index, generation in generations.items():
                self.assertEqual(sorted(body(individuals[i]) for i in generation.population), initial,
                                 "%s generation %d" % (mode, index))

    def test_same_seed_same_run_with_other_thread_count(self):
        _, a, ga = self.run_to_end("lamarckian", 1, "/a/learn")
        _, b, gb = self.run_to_end("lamarckian", 1, "/b/learn")
        self.assertEqual({i: essence(m) for i, m in a.items()}, {i: essence(m) for i, m in b.items()})
        self.assertEqual({g: tuple(m.population) for g, m in ga.items()},
                         {g: tuple(m.population) for g, m in gb.items()})
        _, c, _ = self.run_to_end("lamarckian", 2, "/a/learn")
        self.assertNotEqual(essence(a[0]), essence(c[0]))

    def test_resume_after_kill_equals_unbroken_run(self):
        # A newborn without hinges is recorded as soon as it is bred (it is not learned), so a
        # generation whose newborns all lack hinges is written at once and cannot be cut: take
        # the first seed whose second generation has a newborn to learn.
        population = self.settings["population"]
        for seed in range(1, 11):
            _, unbroken, unbroken_generations = self.run_to_end("lamarckian", seed, "/a/learn")
            if any(m.was_learned for i, m in unbroken.items() if i >= population):
                break
        bag = os.path.join(self.dir, "killed.bag")
        # One Learn request at a time, so that the bag grows newborn by newborn and the kill
        # lands inside a generation (a deployment setting: the results do not depend on it).
        process = self.evolver("lamarckian", seed, bag, extra=("_max_in_flight:=1",))
        deadline = time.time() + 600
        killed_at = None
        while time.time() < deadline and process.poll() is None:
            time.sleep(0.05)
            try:
                _, individuals, _ = read_bag(bag)
            except Exception:  # the bag may be between writes
                continue
            if len(individuals) > population:  # inside the second generation
                process.send_signal(signal.SIGKILL)
                process.wait()
                killed_at = len(individuals)
                break
        self.assertIsNotNone(killed_at, "the run ended before it could be killed mid-generation")
        self.assertLess(killed_at, self.expected_counts()[0])
        _, before_resume, _ = read_bag(bag)
        process = self.evolver("lamarckian", seed, bag)
        _, err = process.communicate(timeout=900)
        self.assertEqual(process.returncode, 0, err.decode()[-2000:])
        info, resumed, resumed_generations = read_bag(bag)
        # Nothing recorded before the kill is lost, and the end is that of the unbroken run.
        for i, msg in before_resume.items():
            self.assertEqual(essence(resumed[i]), essence(msg))
        self.assertEqual({i: essence(m) for i, m in resumed.items()}, {i: essence(m) for i, m in unbroken.items()})
        self.assertEqual({g: tuple(m.population) for g, m in resumed_generations.items()},
                         {g: tuple(m.population) for g, m in unbroken_generations.items()})

    def test_exported_robot_reproduces_its_recorded_fitness(self):
        _, individuals, generations = self.run_to_end("lamarckian", 1)
        bag = self.bags[("lamarckian", 1, "/a/learn")]
        robot = os.path.join(self.dir, "best.yaml")
        config = os.path.join(self.dir, "best_config.yaml")
        out = subprocess.run(["rosrun", "lamarck_evolution", "export_robot", bag, "--best", "--out", robot,
                              "--config-out", config], capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        last = generations[max(generations)]
        best = max((individuals[i] for i in last.population), key=lambda m: (m.fitness_after, -m.id))
        self.assertIn("individual %d," % best.id, out.stdout)
        evaluated = subprocess.run(["rosrun", "lamarck_sim", "evaluate", robot, "--config", config],
                                   capture_output=True, text=True, timeout=300)
        self.assertEqual(evaluated.returncode, 0, evaluated.stderr)
        self.assertEqual(json.loads(evaluated.stdout.strip().splitlines()[-1])["fitness"], best.fitness_after)
        # An id the bag does not hold: a message, no file.
        missing = subprocess.run(["rosrun", "lamarck_evolution", "export_robot", bag, "9999", "--out",
                                  os.path.join(self.dir, "none.yaml")], capture_output=True, text=True, timeout=120)
        self.assertNotEqual(missing.returncode, 0)
        self.assertIn("no individual 9999", missing.stderr)

    def test_progress_messages_are_consistent(self):
        self.run_to_end("lamarckian", 1)  # at least one run; the others' messages count too
        s = self.settings
        self.assertGreater(len(self.progress), 0)
        for msg in list(self.progress):
            self.assertEqual(msg.generations, s["generations"])
            self.assertLess(msg.generation, msg.generations)
            self.assertIn(msg.individuals_total, (s["population"], s["offspring"]))
            self.assertLessEqual(msg.individuals_done, msg.individuals_total)
            self.assertGreaterEqual(msg.evaluations_per_second, 0.0)
            for eta in (msg.eta_seconds, msg.eta_generation_seconds):
                self.assertTrue(eta >= 0.0 or eta == -1.0, eta)  # -1: not known yet
            if msg.eta_seconds >= 0.0 and msg.eta_generation_seconds >= 0.0:
                self.assertLessEqual(msg.eta_generation_seconds, msg.eta_seconds)
            if msg.generation == msg.generations - 1 and msg.individuals_done == msg.individuals_total:
                self.assertEqual((msg.eta_seconds, msg.eta_generation_seconds), (0.0, 0.0))
        # Once newborns are learned, the time left is estimated.
        self.assertTrue(any(msg.eta_seconds > 0.0 for msg in self.progress))
        # Each complete run ends with one message marked as its end, at the last generation.
        finished = [msg for msg in self.progress if msg.finished]
        self.assertGreater(len(finished), 0)
        for msg in finished:
            self.assertEqual((msg.generation, msg.individuals_done, msg.eta_seconds),
                             (s["generations"] - 1, msg.individuals_total, 0.0))

    def test_the_learner_counts_what_its_sim_server_evaluates(self):
        _, individuals, _ = self.run_to_end("lamarckian", 1)
        # Learner /a served this run (and maybe others): its count covers every evaluation of the
        # run's newborns (and the runs that record the learned brains' motions).
        needed = sum(i.evaluations for i in individuals.values())

        def settled():
            return bool(self.counts) and self.counts[-1].open_requests == 0 and self.counts[-1].evaluations >= needed

        deadline = time.time() + 30
        while time.time() < deadline and not settled():
            time.sleep(0.1)
        self.assertGreater(len(self.counts), 1)
        self.assertEqual(self.counts[-1].open_requests, 0)
        self.assertGreaterEqual(self.counts[-1].evaluations, needed)
        values = [c.evaluations for c in self.counts]
        self.assertEqual(values, sorted(values), "the count never goes down")
        # The evolver's rate is the sim servers' work: positive once learning has begun.
        self.assertTrue(any(msg.evaluations_per_second > 0.0 for msg in self.progress))

    # ----------------------------------------------------------------------------------------
    # The inheritance twin (docs/inheritance_twin.md)

    def copying_config(self, twin):
        """The test's configuration with bodies copied from the first parent unmutated (so many
        newborns have their brain parent's body) and a whole population of newborns, the twin on
        or off (the generations stay the test's: its progress test reads every run's messages)."""
        path = os.path.join(self.dir, "copying_twin_%s.yaml" % ("on" if twin else "off"))
        with open(path, "w") as stream:
            stream.write("base: %s\ncppn:\n  crossover: first_parent\nevolution:\n  mutation_probability: 0.0\n"
                         "  offspring: 4\n  inheritance_twin: %s\n"
                         % (self.config, "true" if twin else "false"))
        return path

    def twin_run(self, mode, twin):
        key = (mode, "twin", twin)
        if key not in self.runs:
            bag = os.path.join(self.dir, "%s_twin_%s.bag" % (mode, "on" if twin else "off"))
            process = self.evolver(mode, 5, bag, extra=("_config:=" + self.copying_config(twin),))
            _, err = process.communicate(timeout=900)
            self.assertEqual(process.returncode, 0, err.decode()[-2000:])
            self.runs[key] = read_bag(bag)
            self.bags[key] = bag
        return self.runs[key]

    @staticmethod
    def brain_parent(individuals, newborn):
        first, second = (individuals[p] for p in newborn.parent_ids)
        return second if second.fitness_before > first.fitness_before else first  # before_learning, ties first

    def test_every_learned_newborn_has_an_exact_twin(self):
        for mode, sign in (("lamarckian", -1.0), ("darwinian", 1.0)):
            _, individuals, _ = self.twin_run(mode, True)
            same_body = 0
            for individual in individuals.values():
                expected = individual.generation > 0 and individual.was_learned
                self.assertEqual(individual.has_twin, expected, "%s %d" % (mode, individual.id))
                if not expected:
                    continue
                parent = self.brain_parent(individuals, individual)
                gain = individual.fitness_twin - individual.fitness_before
                self.assertEqual(individual.inheritance_gain, -gain if mode == "lamarckian" else gain)
                if parent.body.modules != individual.body.modules or not parent.was_learned:
                    continue
                same_body += 1
                # Lamarckian: inherited minus the parent's learned change; Darwinian: plus it. Two
                # weights read from one genotype cell (stacked hinges) read the same gene at birth;
                # write-back keeps the later one's change there, so those are left out.
                shared = {w for w in parent.inherited.weights if list(parent.inherited.weights).count(w) > 1}
                for k, (twin, inherited) in enumerate(zip(individual.twin.weights, individual.inherited.weights)):
                    if parent.inherited.weights[k] in shared:
                        continue
                    change = parent.learned.weights[k] - parent.inherited.weights[k]
                    self.assertAlmostEqual(twin, inherited + sign * change, delta=1e-12,
                                           msg="%s %d weight %d" % (mode, individual.id, k))
            self.assertGreater(same_body, 0, mode)

    def test_evaluate_gives_the_recorded_twin_fitness(self):
        _, individuals, _ = self.twin_run("lamarckian", True)
        bag = self.bags[("lamarckian", "twin", True)]
        newborn = next(i for i in individuals.values() if i.has_twin)
        robot = os.path.join(self.dir, "twin.yaml")
        config = os.path.join(self.dir, "twin_config.yaml")
        out = subprocess.run(["rosrun", "lamarck_evolution", "export_robot", bag, str(newborn.id), "--twin",
                              "--out", robot, "--config-out", config], capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("of its inheritance twin", out.stdout)
        evaluated = subprocess.run(["rosrun", "lamarck_sim", "evaluate", robot, "--config", config],
                                   capture_output=True, text=True, timeout=300)
        self.assertEqual(evaluated.returncode, 0, evaluated.stderr)
        self.assertEqual(json.loads(evaluated.stdout.strip().splitlines()[-1])["fitness"], newborn.fitness_twin)
        initial = next(i for i in individuals.values() if i.generation == 0)
        refused = subprocess.run(["rosrun", "lamarck_evolution", "export_robot", bag, str(initial.id), "--twin",
                                  "--out", os.path.join(self.dir, "none.yaml")], capture_output=True, text=True,
                                 timeout=120)
        self.assertEqual(refused.returncode, 1)
        self.assertIn("has no inheritance twin", refused.stderr)

    def test_a_run_without_twins_is_the_same_run(self):
        twin_fields = {"has_twin", "twin", "fitness_twin", "inheritance_gain", "trajectory"}
        for mode in ("lamarckian", "darwinian"):
            _, with_twins, generations = self.twin_run(mode, True)
            _, without, generations_without = self.twin_run(mode, False)
            self.assertEqual(sorted(with_twins), sorted(without))
            for i, a in with_twins.items():
                b = without[i]
                self.assertFalse(b.has_twin)
                for field in a.__slots__:
                    if field not in twin_fields:
                        self.assertEqual(getattr(a, field), getattr(b, field), "%s %d %s" % (mode, i, field))
                self.assertEqual(a.trajectory.core, b.trajectory.core)
            self.assertEqual({g: tuple(m.population) for g, m in generations.items()},
                             {g: tuple(m.population) for g, m in generations_without.items()})

    def test_resume_refuses_another_run(self):
        bag = os.path.join(self.dir, "other.bag")
        process = self.evolver("darwinian", 3, bag)
        _, err = process.communicate(timeout=900)
        self.assertEqual(process.returncode, 0, err.decode()[-2000:])
        process = self.evolver("lamarckian", 3, bag)
        _, err = process.communicate(timeout=60)
        self.assertNotEqual(process.returncode, 0)
        self.assertIn("different run", err.decode())


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "evolution_runs", EvolutionTest)
