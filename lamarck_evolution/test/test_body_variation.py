#!/usr/bin/env python3
"""The body_variation command and compare_body_variation: genomes recorded from MultiNEAT 0.10
(as the original code ran it) give, converted, the same CPPN outputs at every query of their
development and the same bodies; the share of mutated children whose genome is unchanged
follows cppn.severe_mutation_prob; the side-by-side comparison finds no difference between a
sample and itself and finds one where the variation differs."""
import json
import os
import subprocess
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MULTINEAT = os.path.join(os.path.dirname(__file__), "data", "multineat_genomes.jsonl")
PAPER_CODE = os.path.join(ROOT, "config", "paper_code.yaml")
PAPER = os.path.join(ROOT, "config", "paper.yaml")


def body_variation(*args):
    out = subprocess.run(["rosrun", "lamarck_evolution", "body_variation", *args], capture_output=True, text=True,
                         timeout=300)
    return out.returncode, out.stdout, out.stderr


def sample(config, genomes):
    code, out, err = body_variation("sample", "--config", config, "--genomes", str(genomes))
    if code != 0:
        raise AssertionError(err)
    return [json.loads(line) for line in out.splitlines() if line.strip()]


class CompareWithMultiNeatTest(unittest.TestCase):
    def test_converted_genomes_evaluate_and_develop_as_in_multineat(self):
        code, out, err = body_variation("compare", MULTINEAT, "--config", PAPER_CODE)
        self.assertEqual(code, 0, err)
        answer = json.loads(out)
        self.assertEqual(answer["genomes"], 10)
        self.assertGreater(answer["queries"], 50)
        self.assertLessEqual(answer["largest_output_difference"], 1e-9)
        self.assertEqual(answer["bodies_differ"], 0)

    def test_the_comparison_sees_a_different_development(self):
        # paper.yaml takes the highest output where the original code took the lowest.
        code, out, err = body_variation("compare", MULTINEAT, "--config", PAPER)
        self.assertEqual(code, 0, err)
        self.assertGreater(json.loads(out)["bodies_differ"], 0)

    def test_a_missing_file_is_a_clear_error(self):
        code, _, err = body_variation("compare", "/nonexistent.jsonl")
        self.assertNotEqual(code, 0)
        self.assertIn("cannot read", err)


class SampleTest(unittest.TestCase):
    def test_about_a_quarter_of_children_keep_the_genome(self):
        records = sample(PAPER_CODE, 400)
        self.assertEqual(len(records), 400)
        share = sum(r["unchanged"] for r in records) / len(records)
        # MultiNEAT's rate is 0.23 (docs/paper_vs_code.md); binomial(400) standard deviation 0.021.
        self.assertGreater(share, 0.16)
        self.assertLess(share, 0.31)
        for r in records:
            self.assertTrue(all(0.05 <= a <= 6.0 for a in r["parent_slopes"]))

    def test_no_severe_no_op_means_every_child_changes(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write(f"base: {PAPER_CODE}\ncppn:\n  severe_mutation_prob: 0.0\n")
            path = f.name
        try:
            records = sample(path, 200)
        finally:
            os.unlink(path)
        self.assertEqual(sum(r["unchanged"] for r in records), 0)


class CompareScriptTest(unittest.TestCase):
    def run_compare(self, a, b):
        out = subprocess.run(["rosrun", "lamarck_evolution", "compare_body_variation", a, b], capture_output=True,
                             text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        return {line[:40].strip(): float(line.rsplit("p=", 1)[1]) for line in out.stdout.splitlines()}

    def test_a_sample_against_itself_and_against_another_variation(self):
        with tempfile.TemporaryDirectory() as tmp:
            code_file = os.path.join(tmp, "code.jsonl")
            uniform_file = os.path.join(tmp, "uniform.jsonl")
            uniform_config = os.path.join(tmp, "uniform.yaml")
            with open(uniform_config, "w") as f:
                f.write(f"base: {PAPER_CODE}\ncppn:\n  mutation_operator: uniform\n")
            for path, config in ((code_file, PAPER_CODE), (uniform_file, uniform_config)):
                with open(path, "w") as f:
                    f.write("\n".join(json.dumps(r) for r in sample(config, 600)) + "\n")
            same = self.run_compare(code_file, code_file)
            self.assertTrue(all(p > 0.99 for p in same.values()), same)
            # The uniform operators never leave a genome unchanged.
            different = self.run_compare(code_file, uniform_file)
            self.assertLess(different["child genome unchanged"], 1e-6)


if __name__ == "__main__":
    unittest.main()
