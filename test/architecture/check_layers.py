#!/usr/bin/env python3
"""Checks the #include lines of the library against the layers of the user manual.

    check_layers.py [--root ROOT] [--manual PATH]
    check_layers.py --self-test

The user manual (ROOT/doc/Proximity_graphs.txt by default) has a section that starts with the
line `\\section pg_architecture Architecture` and holds a Markdown table

    | layer | rank | headers |
    |:------|:-----|:--------|
    | vocabulary | 1 | `Edge_list.h`, `parameters.h` |
    | platform | 2 | `internal/platform/` |
    | umbrella | 15 | `<CGAL/proximity_graphs.h>` |

Entries in backticks are paths relative to include/CGAL/Proximity_graphs/, a trailing `/`
meaning every header in that folder and below; `<CGAL/...>` names a header by its include path
(include/CGAL/...). Several layers may share a rank (peers).

The check fails (exit status 1) when
  - a header under include/CGAL/ belongs to no layer or to two layers, or the table names a path
    that does not exist (or is malformed);
  - a header of the library includes (`#include <...>` or `"..."`, outside comments) a header
    of the library that is neither in its own layer nor in a layer of strictly lower rank (so
    peers may not include each other):
        FILE:LINE: includes TARGET (layer X, rank a) from layer Y (rank b)
  - a file under tools/, benchmark/ or examples/ includes a header under
    CGAL/Proximity_graphs/internal/ (the tests may).
It prints every problem and a summary; exit status 0 when there is none, 2 on a usage error.

--self-test builds small trees in a temporary folder, runs the check on them and compares what
it reports with what it must report (each kind of problem once), so that the check is known to
be able to fail.

Python 3 standard library only.
"""

import argparse
import contextlib
import io
import os
import re
import shutil
import sys
import tempfile

SECTION_LINE = "\\section pg_architecture Architecture"
HEADER_CELLS = ["layer", "rank", "headers"]
PUBLIC_DIR = "include/CGAL/Proximity_graphs"
INCLUDE_DIR = "include"
LIBRARY_DIR = "include/CGAL"
INTERNAL_PREFIX = "CGAL/Proximity_graphs/internal/"
HEADER_SUFFIXES = (".h", ".hh", ".hpp", ".hxx", ".ipp", ".inl", ".tpp")
SOURCE_SUFFIXES = HEADER_SUFFIXES + (".c", ".cc", ".cpp", ".cxx", ".C")
CLIENT_DIRS = ("tools", "benchmark", "examples")

INCLUDE_RE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*([<"])([^>"\n]+)[>"]')


class Layer:
    def __init__(self, name, rank, line):
        self.name = name
        self.rank = rank
        self.line = line

    def describe(self):
        return "layer %s, rank %d" % (self.name, self.rank)


def split_row(line):
    """The cells of a Markdown table row, or None when the line is not a row."""
    s = line.strip()
    if not s.startswith("|"):
        return None
    s = s[1:]
    if s.endswith("|"):
        s = s[:-1]
    return [c.strip() for c in s.split("|")]


def is_separator(cells):
    return bool(cells) and all(re.fullmatch(r":?-+:?", c) for c in cells)


def read_table(manual, problems):
    """The rows of the architecture table: a list of (line number, name, rank text, entries)."""
    try:
        with open(manual, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        problems.append("%s: cannot read the manual: %s" % (manual, e.strerror))
        return None
    start = None
    for i, line in enumerate(lines):
        if line.strip() == SECTION_LINE:
            start = i
            break
    if start is None:
        problems.append("%s: no line '%s': the manual has no architecture section" % (manual, SECTION_LINE))
        return None
    end = len(lines)
    for i in range(start + 1, len(lines)):
        if lines[i].lstrip().startswith("\\section "):
            end = i
            break
    header = None
    for i in range(start + 1, end):
        cells = split_row(lines[i])
        if cells is not None and [c.lower() for c in cells] == HEADER_CELLS:
            header = i
            break
    if header is None:
        problems.append("%s:%d: the architecture section has no table with the header row '| layer | rank | headers |'"
                        % (manual, start + 1))
        return None
    if header + 1 >= end or not is_separator(split_row(lines[header + 1]) or []):
        problems.append("%s:%d: the layer table's header row is not followed by a separator row such as '|---|---|---|'"
                        % (manual, header + 1))
        return None
    rows = []
    for i in range(header + 2, end):
        cells = split_row(lines[i])
        if cells is None:
            break
        if len(cells) != 3:
            problems.append("%s:%d: a row of the layer table needs 3 cells (layer, rank, headers), found %d"
                            % (manual, i + 1, len(cells)))
            continue
        rows.append((i + 1, cells[0], cells[1], re.findall(r"`([^`]*)`", cells[2]), cells[2]))
    if not rows:
        problems.append("%s:%d: the layer table has no rows" % (manual, header + 1))
    return rows


def rel(root, path):
    return os.path.relpath(path, root).replace(os.sep, "/")


def walk_files(top, suffixes):
    found = []
    for d, dirs, files in os.walk(top):
        dirs.sort()
        for name in sorted(files):
            if name.endswith(suffixes):
                found.append(os.path.join(d, name))
    return found


def strip_comments(text):
    """The text with every comment replaced by spaces (line breaks kept), string and character
    literals (raw strings included) left as they are."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == "/" and i + 1 < n and text[i + 1] == "/":
            j = i
            while j < n and text[j] != "\n":
                # a backslash at the end of the line continues the comment
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    out.append(" \n")
                    j += 2
                    continue
                out.append(" ")
                j += 1
            i = j
        elif c == "/" and i + 1 < n and text[i + 1] == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and i + 1 < n and text[i + 1] == '"' and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^ ()\\\t\n]{0,16})\(', text[i:])
            if m:
                close = ")" + m.group(1) + '"'
                j = text.find(close, i + m.end())
                j = n if j < 0 else j + len(close)
                out.append(text[i:j])
                i = j
            else:
                out.append(c)
                i += 1
        elif c in "\"'":
            # A quote in a preprocessor line such as #include "x.h" is a string too.
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(text[i:j])
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def includes_of(path):
    """(line number, delimiter, written path) of every #include outside comments."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip_comments(f.read())
    found = []
    for number, line in enumerate(text.split("\n"), 1):
        m = INCLUDE_RE.match(line)
        if m:
            found.append((number, m.group(1), m.group(2).strip()))
    return found


def is_library_path(path):
    return path == "CGAL/proximity_graphs.h" or path.startswith("CGAL/Proximity_graphs/")


def resolve(root, includer, delimiter, written):
    """The library header (a path relative to ROOT/include, '/'-separated) that an include names,
    or None when it names no header of the library (CGAL/Proximity_graphs/... or the umbrella).
    A "..." include is looked for first in the includer's folder, then on the include path."""
    if delimiter == '"':
        local = os.path.normpath(os.path.join(os.path.dirname(includer), written))
        if os.path.isfile(local):
            r = os.path.relpath(local, os.path.join(root, INCLUDE_DIR)).replace(os.sep, "/")
            return r if is_library_path(r) else None
    r = os.path.normpath(written).replace(os.sep, "/")
    return r if is_library_path(r) else None


def check(root, manual):
    """Runs the check; returns (exit status, list of output lines)."""
    out = []
    problems = []
    rows = read_table(manual, problems)
    if rows is None:
        out.extend(problems)
        out.append("layer check FAILED: %s" % problems[-1].split(": ", 1)[-1])
        return 1, out

    lib_root = os.path.join(root, LIBRARY_DIR)
    if not os.path.isdir(lib_root):
        out.append("%s: no folder %s" % (root, LIBRARY_DIR))
        out.append("layer check FAILED")
        return 1, out
    headers = [rel(os.path.join(root, INCLUDE_DIR), p) for p in walk_files(lib_root, HEADER_SUFFIXES)]
    header_set = set(headers)

    layers = {}
    owners = {h: [] for h in headers}
    manual_name = manual
    if os.path.abspath(manual).startswith(os.path.abspath(root) + os.sep):
        manual_name = rel(os.path.abspath(root), os.path.abspath(manual))
    for line, name, rank_text, entries, cell in rows:
        where = "%s:%d" % (manual_name, line)
        if not name:
            problems.append("%s: a layer without a name" % where)
            continue
        if not re.fullmatch(r"[0-9]+", rank_text):
            problems.append("%s: layer %s: the rank must be a whole number, not '%s'" % (where, name, rank_text))
            continue
        if name in layers:
            problems.append("%s: layer %s appears twice in the table (first on line %d)" % (where, name, layers[name].line))
            continue
        layer = Layer(name, int(rank_text), line)
        layers[name] = layer
        if not entries:
            problems.append("%s: layer %s names no headers (write them in backticks: `Edge_list.h`)" % (where, name))
        for entry in entries:
            if entry.startswith("<") and entry.endswith(">"):
                target = entry[1:-1].strip()
            else:
                target = "CGAL/Proximity_graphs/" + entry
            full = os.path.normpath(os.path.join(root, INCLUDE_DIR, target))
            if target.endswith("/"):
                if not os.path.isdir(full):
                    problems.append("%s: layer %s names `%s`, but the folder %s/%s does not exist"
                                    % (where, name, entry, INCLUDE_DIR, target.rstrip("/")))
                    continue
                prefix = target
                members = [h for h in headers if h.startswith(prefix)]
                if not members:
                    problems.append("%s: layer %s names `%s`, which holds no headers" % (where, name, entry))
            else:
                if target not in header_set:
                    what = "is a folder (write `%s/`)" % entry if os.path.isdir(full) else "does not exist"
                    problems.append("%s: layer %s names `%s`, but %s/%s %s" % (where, name, entry, INCLUDE_DIR, target, what))
                    continue
                members = [target]
            for h in members:
                if layer not in owners[h]:
                    owners[h].append(layer)

    layer_of = {}
    for h in headers:
        if not owners[h]:
            problems.append("%s/%s: belongs to no layer of the table in %s" % (INCLUDE_DIR, h, manual_name))
        elif len(owners[h]) > 1:
            problems.append("%s/%s: belongs to %d layers (%s)" % (
                INCLUDE_DIR, h, len(owners[h]), ", ".join("%s, rank %d" % (l.name, l.rank) for l in owners[h])))
        else:
            layer_of[h] = owners[h][0]

    violations = []
    include_lines = 0
    for h in headers:
        path = os.path.join(root, INCLUDE_DIR, h)
        for number, delimiter, written in includes_of(path):
            target = resolve(root, path, delimiter, written)
            if target is None:
                continue
            include_lines += 1
            where = "%s/%s:%d" % (INCLUDE_DIR, h, number)
            if target not in header_set:
                violations.append("%s: includes %s, which is not a header of the library" % (where, target))
                continue
            mine, theirs = layer_of.get(h), layer_of.get(target)
            if mine is None or theirs is None:
                continue  # reported above
            if theirs is mine or theirs.rank < mine.rank:
                continue
            violations.append("%s: includes %s (layer %s, rank %d) from layer %s (rank %d)"
                              % (where, target, theirs.name, theirs.rank, mine.name, mine.rank))

    client_files = 0
    for d in CLIENT_DIRS:
        top = os.path.join(root, d)
        if not os.path.isdir(top):
            continue
        for path in walk_files(top, SOURCE_SUFFIXES):
            client_files += 1
            for number, delimiter, written in includes_of(path):
                target = resolve(root, path, delimiter, written)
                if target is not None and target.startswith(INTERNAL_PREFIX):
                    violations.append("%s:%d: includes %s, an internal header, from %s/ (only the library and the tests "
                                      "may include CGAL/Proximity_graphs/internal/)" % (rel(root, path), number, target, d))

    out.extend(problems)
    out.extend(violations)
    summary = ("%d headers in %d layers (%d ranks), %d includes of library headers, %d files of %s; "
               "%d problems with the table, %d violations" % (
                   len(headers), len(layers), len({l.rank for l in layers.values()}), include_lines, client_files,
                   ", ".join(d + "/" for d in CLIENT_DIRS), len(problems), len(violations)))
    failed = bool(problems or violations)
    out.append("layer check %s: %s" % ("FAILED" if failed else "passed", summary))
    return (1 if failed else 0), out


# ---------------------------------------------------------------------------------------------
# Self-test

SELF_TEST_MANUAL = """\\page Chapter_Proximity_graphs Proximity Graphs

\\section pg_intro Introduction

Text. | not | a table |

\\section pg_architecture Architecture

Each header belongs to one layer.

| layer | rank | headers |
|:------|:-----|:--------|
| vocabulary | 1 | `Edge_list.h`, `parameters.h` |
| platform | 2 | `internal/platform/` |
| Delaunay engine | 3 | `internal/delaunay/` |
| metric engine | 3 | `internal/metric/` |
| graphs | 4 | `gabriel_graph.h`, `internal/metric/Twice.h`, `no_such_header.h`, `no_such_folder/` |
| umbrella | 5 | `<CGAL/proximity_graphs.h>` |

What each layer holds.

\\section pg_examples Examples

| layer | rank | headers |
|---|---|---|
| ignored | 1 | `unassigned.h` |
"""

SELF_TEST_FILES = {
    # vocabulary: no includes of the library; the includes in comments are ignored.
    "include/CGAL/Proximity_graphs/Edge_list.h": """#ifndef EDGE_LIST_H
#define EDGE_LIST_H
#include <vector>
// #include <CGAL/Proximity_graphs/gabriel_graph.h>
/* #include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/proximity_graphs.h> */
const char* s = "// not a comment"; /* a comment */ // #include <CGAL/Proximity_graphs/internal/metric/Grid.h>
#endif
""",
    # the same layer: allowed; a "/*" in a string opens no comment: line 4 is an upward include
    "include/CGAL/Proximity_graphs/parameters.h": """#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Kernel_traits.h>
const char* open_comment = "/*"; const char quote = '"';
#include <CGAL/Proximity_graphs/gabriel_graph.h>
const char* close_comment = "*/";
""",
    # lower rank: allowed (line 2)
    "include/CGAL/Proximity_graphs/internal/platform/parallel.h": """#pragma once
#include <CGAL/Proximity_graphs/Edge_list.h>
""",
    # an upward include in the "..." form, line 3
    "include/CGAL/Proximity_graphs/internal/platform/Memory_hints.h": """#pragma once
#include <cstddef>
#  include "CGAL/Proximity_graphs/internal/delaunay/Site_set.h"
""",
    # a peer include (line 2), and a relative "..." include of a lower layer (allowed)
    "include/CGAL/Proximity_graphs/internal/delaunay/Site_set.h": """#pragma once
#include <CGAL/Proximity_graphs/internal/metric/Grid.h>
#include "../platform/parallel.h"
""",
    "include/CGAL/Proximity_graphs/internal/metric/Grid.h": """#pragma once
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>
""",
    # in two layers (internal/metric/ and graphs)
    "include/CGAL/Proximity_graphs/internal/metric/Twice.h": "#pragma once\n",
    # lower layers are allowed; the umbrella (line 4) is above
    "include/CGAL/Proximity_graphs/gabriel_graph.h": """#pragma once
#include <CGAL/Proximity_graphs/internal/delaunay/Site_set.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/proximity_graphs.h>
""",
    # in no layer (the table of another section does not count)
    "include/CGAL/Proximity_graphs/unassigned.h": "#pragma once\n",
    "include/CGAL/proximity_graphs.h": """#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>
""",
    # a tool that includes an internal header (line 3); the public and commented ones are fine
    "tools/tool.cpp": """#include <CGAL/proximity_graphs.h>
// #include <CGAL/Proximity_graphs/internal/metric/Grid.h>
#include <CGAL/Proximity_graphs/internal/metric/Grid.h>
#include "cli_error.h"
int main() {}
""",
    "tools/cli_error.h": "#pragma once\n",
    # a benchmark header that includes one in the "..." form (line 1)
    "benchmark/bench.h": '#include "CGAL/Proximity_graphs/internal/platform/parallel.h"\n',
    "examples/example.cpp": "#include <CGAL/Proximity_graphs/gabriel_graph.h>\nint main() {}\n",
    # the tests may include internal headers
    "test/test_internal.cpp": "#include <CGAL/Proximity_graphs/internal/metric/Grid.h>\n",
}

SELF_TEST_EXPECTED = [
    "include/CGAL/Proximity_graphs/parameters.h:4: includes CGAL/Proximity_graphs/gabriel_graph.h (layer graphs, rank 4) from layer vocabulary (rank 1)",
    "doc/Proximity_graphs.txt:17: layer graphs names `no_such_header.h`, but include/CGAL/Proximity_graphs/no_such_header.h does not exist",
    "doc/Proximity_graphs.txt:17: layer graphs names `no_such_folder/`, but the folder include/CGAL/Proximity_graphs/no_such_folder does not exist",
    "include/CGAL/Proximity_graphs/internal/metric/Twice.h: belongs to 2 layers (metric engine, rank 3, graphs, rank 4)",
    "include/CGAL/Proximity_graphs/unassigned.h: belongs to no layer of the table in doc/Proximity_graphs.txt",
    "include/CGAL/Proximity_graphs/gabriel_graph.h:4: includes CGAL/proximity_graphs.h (layer umbrella, rank 5) from layer graphs (rank 4)",
    "include/CGAL/Proximity_graphs/internal/delaunay/Site_set.h:2: includes CGAL/Proximity_graphs/internal/metric/Grid.h (layer metric engine, rank 3) from layer Delaunay engine (rank 3)",
    "include/CGAL/Proximity_graphs/internal/platform/Memory_hints.h:3: includes CGAL/Proximity_graphs/internal/delaunay/Site_set.h (layer Delaunay engine, rank 3) from layer platform (rank 2)",
    "tools/tool.cpp:3: includes CGAL/Proximity_graphs/internal/metric/Grid.h, an internal header, from tools/ (only the library and the tests may include CGAL/Proximity_graphs/internal/)",
    "benchmark/bench.h:1: includes CGAL/Proximity_graphs/internal/platform/parallel.h, an internal header, from benchmark/ (only the library and the tests may include CGAL/Proximity_graphs/internal/)",
]


def write_tree(base, files, manual_text):
    for name, text in files.items():
        path = os.path.join(base, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    if manual_text is not None:
        os.makedirs(os.path.join(base, "doc"), exist_ok=True)
        with open(os.path.join(base, "doc", "Proximity_graphs.txt"), "w", encoding="utf-8") as f:
            f.write(manual_text)


def self_test():
    failures = []

    def expect(what, condition, output):
        if condition:
            print("ok: " + what)
        else:
            failures.append(what)
            print("FAILED: " + what)
            for line in output:
                print("    | " + line)

    tmp = tempfile.mkdtemp(prefix="pg_layers_selftest.")
    try:
        # 1. A tree with one problem of each kind.
        bad = os.path.join(tmp, "bad")
        write_tree(bad, SELF_TEST_FILES, SELF_TEST_MANUAL)
        status, out = check(bad, os.path.join(bad, "doc", "Proximity_graphs.txt"))
        reported = out[:-1]
        expect("a tree with problems fails (exit status 1)", status == 1, out)
        for line in SELF_TEST_EXPECTED:
            expect("reported exactly once: " + line, reported.count(line) == 1, out)
        unexpected = [line for line in reported if line not in SELF_TEST_EXPECTED]
        expect("nothing else is reported (the good, same-layer, commented and test includes pass)", not unexpected,
               unexpected)
        expect("the summary counts 4 problems with the table and 6 violations",
               out[-1].startswith("layer check FAILED:") and out[-1].endswith("4 problems with the table, 6 violations"), out)

        # The command line: the same report on stdout, exit status 1.
        buffer = io.StringIO()
        with contextlib.redirect_stdout(buffer):
            status_cli = main(["--root", bad])
        expect("the command line prints the same report and exits with status 1",
               status_cli == 1 and buffer.getvalue().splitlines() == out, buffer.getvalue().splitlines())

        # 2. The same tree made good: every problem removed, the rest kept.
        good_files = dict(SELF_TEST_FILES)
        good_files["include/CGAL/Proximity_graphs/parameters.h"] = good_files[
            "include/CGAL/Proximity_graphs/parameters.h"].replace("#include <CGAL/Proximity_graphs/gabriel_graph.h>\n", "")
        del good_files["include/CGAL/Proximity_graphs/unassigned.h"]
        good_files["include/CGAL/Proximity_graphs/gabriel_graph.h"] = good_files[
            "include/CGAL/Proximity_graphs/gabriel_graph.h"].replace("#include <CGAL/proximity_graphs.h>\n", "")
        good_files["include/CGAL/Proximity_graphs/internal/delaunay/Site_set.h"] = '#include "../platform/parallel.h"\n'
        good_files["include/CGAL/Proximity_graphs/internal/platform/Memory_hints.h"] = "#include <cstddef>\n"
        good_files["tools/tool.cpp"] = "#include <CGAL/proximity_graphs.h>\n// #include <CGAL/Proximity_graphs/internal/metric/Grid.h>\n"
        del good_files["benchmark/bench.h"]
        good_manual = SELF_TEST_MANUAL.replace(", `internal/metric/Twice.h`, `no_such_header.h`, `no_such_folder/`", "")
        good = os.path.join(tmp, "good")
        write_tree(good, good_files, good_manual)
        status, out = check(good, os.path.join(good, "doc", "Proximity_graphs.txt"))
        expect("the corrected tree passes (exit status 0, no report)", status == 0 and len(out) == 1
               and out[0].startswith("layer check passed:") and out[0].endswith("0 problems with the table, 0 violations"), out)

        # 3. Peers are rejected, but the same include is allowed once the ranks differ.
        ranked = good_manual.replace("| Delaunay engine | 3 |", "| Delaunay engine | 4 |").replace(
            "| graphs | 4 |", "| graphs | 5 |").replace("| umbrella | 5 |", "| umbrella | 6 |")
        peer_files = dict(good_files)
        peer_files["include/CGAL/Proximity_graphs/internal/delaunay/Site_set.h"] = \
            "#include <CGAL/Proximity_graphs/internal/metric/Grid.h>\n"
        peers = os.path.join(tmp, "peers")
        write_tree(peers, peer_files, ranked)
        status, out = check(peers, os.path.join(peers, "doc", "Proximity_graphs.txt"))
        expect("an include of a layer of lower rank passes", status == 0, out)

        # 4. Manuals without a usable table.
        for label, text, message in [
            ("no architecture section", good_manual.replace(SECTION_LINE, "\\section pg_other Other"), "no architecture section"),
            ("no layer table", re.sub(r"\| layer \| rank \| headers \|", "| name | rank | headers |", good_manual), "no table"),
            ("no separator row", good_manual.replace("|:------|:-----|:--------|\n", ""), "separator"),
            ("a rank that is not a number", good_manual.replace("| platform | 2 |", "| platform | two |"), "whole number"),
        ]:
            d = os.path.join(tmp, "manual_" + label.replace(" ", "_"))
            write_tree(d, good_files, text)
            status, out = check(d, os.path.join(d, "doc", "Proximity_graphs.txt"))
            expect("a manual with %s fails with a message" % label,
                   status == 1 and any(message in line for line in out), out)
        status, out = check(good, os.path.join(good, "doc", "missing.txt"))
        expect("a missing manual fails with a message", status == 1 and "cannot read the manual" in out[0], out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    if failures:
        print("self-test FAILED: %d of its checks failed" % len(failures))
        return 1
    print("self-test passed")
    return 0


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description="Checks the #include lines of the library against the layer table "
                                                 "of the user manual.")
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")),
                        help="the repository root (default: two folders above this script)")
    parser.add_argument("--manual", help="the user manual (default: ROOT/doc/Proximity_graphs.txt)")
    parser.add_argument("--self-test", action="store_true", help="check the checker on small generated trees")
    args = parser.parse_args(argv)
    if args.self_test:
        return self_test()
    root = os.path.abspath(args.root)
    manual = args.manual if args.manual else os.path.join(root, "doc", "Proximity_graphs.txt")
    status, out = check(root, manual)
    for line in out:
        print(line)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
