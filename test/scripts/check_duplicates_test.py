#!/usr/bin/python3
"""ctest duplicate_check_script: scripts/check_duplicates.py (the duplicate-code check of
scripts/test.sh) on small hand-made trees.

Usage: check_duplicates_test.py (no arguments; python3 -m unittest works too).
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

import check_duplicates as cd  # noqa: E402


def body(tag: str, n: int) -> str:
    """n distinct significant lines, the same for the same tag."""
    return "".join(f"  value_{tag}_{i} = compute({i}, {tag!r});\n" for i in range(n))


class Tree:
    def __init__(self, files):
        self.dir = tempfile.TemporaryDirectory()
        for name, text in files.items():
            path = os.path.join(self.dir.name, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)

    def run(self, *args):
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            rc = cd.main(["--root", self.dir.name, *args])
        return rc, out.getvalue()

    def close(self):
        self.dir.cleanup()


class Normalisation(unittest.TestCase):
    def test_comments_blank_braces_and_preprocessor_lines_are_left_out(self):
        text = ("#include <x>\n\n// a comment\nint a = 1;  // trailing\n}\n};\n"
                "/* block\n still */ int b = 2;\nconst char* s = \"// not a comment\";\n"
                "char c = '/'; int d = 1'000; /* x */ int e;\n")
        lines = cd.significant_lines(text)
        self.assertEqual([line.text for line in lines],
                         ["int a = 1;", "int b = 2;", 'const char* s = "// not a comment";',
                          "char c = '/'; int d = 1'000; int e;"])
        self.assertEqual([line.number for line in lines], [4, 8, 9, 10])

    def test_whitespace_is_collapsed(self):
        self.assertEqual(cd.significant_lines("  a  =\tb ;\n")[0].text, "a = b ;")


class Blocks(unittest.TestCase):
    def test_a_block_of_ten_lines_in_two_files_is_found_with_both_ranges(self):
        t = Tree({"src/a.cc": "int f() {\n" + body("x", 10) + "}\n",
                  "src/b.cc": "// other\nint g() {\n  other();\n" + body("x", 10) + "}\n"})
        try:
            rc, out = t.run()
            self.assertEqual(rc, 1, out)
            self.assertIn("src/a.cc:2-11 and src/b.cc:4-13: 10 lines repeated", out)
            self.assertIn("1 repeated blocks", out)
        finally:
            t.close()

    def test_nine_lines_pass_and_the_threshold_is_an_option(self):
        t = Tree({"src/a.cc": body("x", 9), "src/b.cc": body("x", 9)})
        try:
            self.assertEqual(t.run()[0], 0)
            self.assertEqual(t.run("--min-lines", "9")[0], 1)
        finally:
            t.close()

    def test_a_longer_block_is_reported_once_at_its_full_extent(self):
        t = Tree({"src/a.cc": body("y", 25), "src/b.cc": "x();\n" + body("y", 25)})
        try:
            rc, out = t.run()
            self.assertEqual(rc, 1)
            self.assertEqual(out.count("repeated:"), 1, out)
            self.assertIn("src/a.cc:1-25 and src/b.cc:2-26: 25 lines repeated", out)
        finally:
            t.close()

    def test_blank_lines_and_comments_inside_a_copy_do_not_hide_it(self):
        copy = body("z", 5) + "\n  // note\n\n" + body("w", 5)
        t = Tree({"src/a.cc": body("z", 5) + body("w", 5), "src/b.cc": copy})
        try:
            self.assertEqual(t.run()[0], 1)
        finally:
            t.close()

    def test_a_copy_within_one_file_is_found_but_a_run_of_like_lines_is_not(self):
        same = "  x = 0;\n" * 15
        t = Tree({"src/a.cc": body("q", 10) + "mid();\n" + body("q", 10), "src/b.cc": same})
        try:
            rc, out = t.run()
            self.assertEqual(rc, 1)
            self.assertIn("src/a.cc:1-10 and src/a.cc:12-21", out)
            self.assertNotIn("src/b.cc", out)
        finally:
            t.close()

    def test_an_allowed_pair_is_accepted_and_counted_but_others_are_not(self):
        t = Tree({"src/a.cc": body("x", 10), "src/b.cc": body("x", 10), "src/c.cc": body("x", 10),
                  "allow": "# comment line\nsrc/b.cc src/a.cc  # why\n"})
        try:
            rc, out = t.run("--allow", os.path.join(t.dir.name, "allow"))
            self.assertEqual(rc, 1)
            self.assertNotIn("src/a.cc:1-10 and src/b.cc", out)
            self.assertIn("src/a.cc:1-10 and src/c.cc:1-10", out)
            self.assertIn("src/b.cc:1-10 and src/c.cc:1-10", out)
            self.assertIn("(1 accepted by", out)
        finally:
            t.close()

    def test_only_the_given_paths_and_source_extensions_are_read(self):
        t = Tree({"src/a.cc": body("x", 10), "src/notes.txt": body("x", 10),
                  "test/b.cc": body("x", 10)})
        try:
            self.assertEqual(t.run()[0], 0)
            self.assertEqual(t.run("src", "test")[0], 1)
        finally:
            t.close()


class Usage(unittest.TestCase):
    def test_bad_usage_exits_2(self):
        t = Tree({"src/a.cc": "int a;\n", "allow": "just_one_path\n"})
        try:
            self.assertEqual(t.run("missing_dir")[0], 2)
            self.assertEqual(t.run("--min-lines", "1")[0], 2)
            self.assertEqual(t.run("--allow", os.path.join(t.dir.name, "allow"))[0], 2)
            self.assertEqual(t.run("--bogus")[0], 2)
        finally:
            t.close()

    def test_the_repository_default_is_src_and_its_allow_file(self):
        rc, out = io.StringIO(), None
        with contextlib.redirect_stdout(rc):
            code = cd.main([])
        self.assertIn(code, (0, 1))
        self.assertIn("check_duplicates: ", rc.getvalue())


if __name__ == "__main__":
    unittest.main()
