#!/usr/bin/python3
"""The JSON Schemas of docs/schema/ checked against what Tenon reads and prints.

Run by ctest (tests/docs/CMakeLists.txt) with Debian's python3 and its
python3-jsonschema and python3-yaml; one check a run:

  workspaces  every workspace Tenon accepts (`tenon validate` exits 0) among
              examples/, tests/data/, tests/docs/data/ and the loader's fuzz
              seeds is valid against workspace.schema.json (a YAML file is
              read with the YAML 1.2 core schema, as Tenon reads it, then
              checked as JSON), and the structural mistakes of the bad-input
              corpus (an unknown key, a wrong type, a list of the wrong
              length, ...) are rejected by the schema as by Tenon;
  outputs     the --json documents of validate, plan (also --trace and
              --commands), solve and access on the examples and on
              tests/docs/data, and the error documents of the bad-input
              corpus and of usage errors, are valid against their schemas,
              each run with the exit status its status implies;
  renames     every field of those documents (and of the examples), renamed,
              makes its schema reject the document: the schemas are closed
              where docs/schema/README.md says they are;
  self-contained
              no file of the source tree refers to the planning folder that
              lies beside the repository and is not in a clone.

Exits 0 when the check holds, 1 with every disagreement listed otherwise.
"""

import argparse
import copy
import json
import os
import re
import subprocess
import sys

import jsonschema
import yaml


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML reads YAML 1.1 (`yes` is true, `1e3` a string); Tenon reads
    YAML 1.2. This loader resolves scalars by the 1.2 core schema."""


Yaml12Loader.yaml_implicit_resolvers = {}
for tag, pattern, first in [
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
    ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
    ("tag:yaml.org,2002:float",
     r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
     r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$", list("-+0123456789.")),
]:
    Yaml12Loader.add_implicit_resolver(tag, re.compile(pattern), first)


def construct_int(loader, node):
    text = loader.construct_scalar(node)
    if text.startswith("0o"):
        return int(text[2:], 8)
    if text.startswith("0x"):
        return int(text[2:], 16)
    return int(text)


Yaml12Loader.add_constructor("tag:yaml.org,2002:int", construct_int)


def read_workspace(path):
    with open(path, "rb") as f:
        text = f.read().decode("utf-8")
    if path.endswith(".json"):
        return json.loads(text)
    # Tenon reads the first document of a stream (a second one is a warning).
    return next(iter(yaml.load_all(text, Loader=Yaml12Loader)), None)


class Checker:
    def __init__(self, source, tenon):
        self.source = source
        self.tenon = tenon
        self.failures = []
        self.checked = 0
        schema_dir = os.path.join(source, "docs", "schema")
        self.schemas = {}
        for name in sorted(os.listdir(schema_dir)):
            if name.endswith(".schema.json"):
                with open(os.path.join(schema_dir, name)) as f:
                    self.schemas[name[: -len(".schema.json")]] = json.load(f)
        store = {s["$id"]: s for s in self.schemas.values()}
        self.validators = {}
        for kind, schema in self.schemas.items():
            jsonschema.Draft202012Validator.check_schema(schema)
            resolver = jsonschema.RefResolver.from_schema(schema, store=store)
            self.validators[kind] = jsonschema.Draft202012Validator(
                schema, resolver=resolver, format_checker=jsonschema.FormatChecker())

    def fail(self, what, why):
        self.failures.append("%s: %s" % (what, why))

    def errors(self, kind, document):
        return sorted(self.validators[kind].iter_errors(document), key=lambda e: list(e.absolute_path))

    def rejects(self, kind, document):
        return next(self.validators[kind].iter_errors(document), None) is not None

    def expect_valid(self, kind, document, what):
        self.checked += 1
        errs = self.errors(kind, document)
        for e in errs[:5]:
            path = "/".join(str(p) for p in e.absolute_path)
            self.fail(what, "%s.schema.json rejects it at /%s: %s" % (kind, path, e.message[:300]))

    def run(self, args, what, stdin=None):
        """Runs tenon; returns (exit status, stdout document or None)."""
        proc = subprocess.run([self.tenon] + args, cwd=self.source, input=stdin,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300)
        try:
            document = json.loads(proc.stdout.decode("utf-8"))
        except ValueError as e:
            self.fail(what, "stdout is not one JSON document (%s); exit %d" % (e, proc.returncode))
            document = None
        return proc.returncode, document

    def path(self, *parts):
        return os.path.join(self.source, *parts)

    def files(self, folder, suffixes):
        root = self.path(folder)
        if not os.path.isdir(root):
            return []
        found = []
        for dirpath, _, names in os.walk(root):
            for n in names:
                if n.endswith(suffixes):
                    found.append(os.path.relpath(os.path.join(dirpath, n), self.source))
        return sorted(found)

    # ---------------------------------------------------------------- workspaces
    def workspace_candidates(self):
        out = []
        for folder in ["examples", "tests/data", "tests/docs/data", "fuzz/corpus/loader"]:
            for f in self.files(folder, (".yaml", ".yml", ".json")):
                if not f.startswith("tests/data/bad/"):
                    out.append(f)
        return out

    def check_workspaces(self):
        accepted = 0
        for f in self.workspace_candidates():
            status, _ = self.run(["validate", f, "--json"], "tenon validate " + f)
            if status != 0:
                continue
            accepted += 1
            try:
                document = read_workspace(self.path(f))
            except Exception as e:  # noqa: BLE001 - any reading failure is a finding
                self.fail(f, "Tenon accepts it but the check cannot read it: %s" % e)
                continue
            self.expect_valid("workspace", document, f)
        if accepted < 5:
            self.fail("workspaces", "only %d accepted workspaces found; the examples are missing?" % accepted)
        # Structural mistakes Tenon rejects must be rejected by the schema too
        # (semantic ones, such as a cycle of `order`, are beyond a schema).
        structural = [
            "004-missing-tenon", "005-wrong-version", "006-missing-objects", "007-empty-objects",
            "009-unknown-top-level-key", "015-string-for-number", "016-quoted-number", "017-list-for-map",
            "018-map-for-list", "019-list-for-number", "022-negative-dimension", "023-zero-dimension",
            "029-matrix-three-rows", "036-unknown-operation", "037-wrong-joiner", "040-task-word-count",
            "041-task-not-string", "044-order-not-precedes", "045-order-zero", "047-name-starts-with-digit",
            "049-size-zero-extent", "050-size-two-numbers", "051-unknown-feature-type", "052-missing-dimension",
            "053-dimension-of-other-type", "054-thread-without-internal", "055-internal-not-bool",
            "056-missing-type", "057-unknown-feature-key", "058-unknown-object-key", "059-bad-axis-word",
            "060-center-two-numbers", "061-relation-unknown-predicate", "062-relation-wrong-entity",
            "064-relation-argument-count", "066-distance-without-value", "067-offset-on-opposed",
            "070-relation-unknown-entity", "071-relation-two-predicates", "072-value-on-non-distance",
            "073-distance-negative", "077-tolerance-too-large", "078-tolerance-negative",
            "079-tolerance-unknown-key", "080-top-level-list", "081-hidden-not-bool", "082-fixed-not-bool",
            "083-encompassing-list", "084-matrix-and-position", "085-rotation-three-numbers",
            "087-version-quoted", "088-feature-not-map", "090-feature-name-bad", "091-class-unknown-key",
            "094-json-string-for-number", "097-json-null-dimension",
            "102-negative-chamfer", "103-friction-above-two", "104-negative-friction", "105-zero-mass",
            "107-negative-mass",
        ]
        bad = {os.path.splitext(os.path.basename(f))[0]: f for f in self.files("tests/data/bad", (".yaml", ".json"))}
        for stem in structural:
            if stem not in bad:
                continue  # a corpus file renamed or removed is the corpus's business
            f = bad[stem]
            self.checked += 1
            try:
                document = read_workspace(self.path(f))
            except Exception:  # noqa: BLE001 - unreadable is rejected, as by Tenon
                continue
            if not self.errors("workspace", document):
                self.fail(f, "Tenon rejects it, but workspace.schema.json accepts it")

    # ------------------------------------------------------------------ outputs
    STATUS_EXIT = {
        "plan": {"planned": 0, "infeasible": 1, "undecided": 3},
        "solve": {"solved": 0, "inconsistent": 1, "undecided": 3},
        "access": {"answered": 0, "infeasible": 1, "undecided": 3},
        "execute": {"assembled": 0, "failed": 1, "infeasible": 1, "undecided": 3},
    }

    def check_document(self, args, kind, what=None):
        """Runs `tenon ARGS`; checks the document against `kind`'s schema
        (error's on exit 2) and the exit status against the status."""
        what = what or "tenon " + " ".join(args)
        status, document = self.run(args, what)
        if document is None:
            return None
        if status == 2:
            self.expect_valid("error", document, what)
            return document
        if status not in (0, 1, 3):
            self.fail(what, "exit %d" % status)
            return document
        self.expect_valid(kind, document, what)
        table = self.STATUS_EXIT.get(kind.replace("commands", "plan"))
        if kind == "execute" and isinstance(document, dict) and "trials" in document:
            table = None  # --trials: the rates, exit 0 whatever they are
            if status != 0:
                self.fail(what, "--trials exits %d" % status)
        if table and isinstance(document, dict) and table.get(document.get("status")) != status:
            if not (kind == "plan" and "commands_failure" in document and status == 1):
                self.fail(what, "status %r with exit %d" % (document.get("status"), status))
        if kind == "validate" and status != 0:
            self.fail(what, "validate exits %d" % status)
        return document

    def outputs(self):
        """(args, kind) of every document the outputs and renames checks read."""
        runs = []
        examples = self.files("examples", (".yaml", ".json"))
        extra = self.files("tests/docs/data", (".yaml", ".json"))
        for f in examples + extra:
            runs.append((["validate", f, "--json"], "validate"))
            runs.append((["plan", f, "--json", "--answers", "no"], "plan"))
            runs.append((["plan", f, "--json", "--trace", "--answers", "yes"], "plan"))
            runs.append((["plan", f, "--json", "--geometry", "off"], "plan"))  # undecided where a question is left
            runs.append((["plan", f, "--json", "--commands", "--answers", "no"], "plan"))
            runs.append((["solve", f, "--json"], "solve"))
        # Workspaces with an arm: their steps carry the robot's reach and paths.
        arms = [f for f in self.files("tests/data/motion", (".yaml",)) if not f.endswith("wall.yaml")]
        for f in arms:
            runs.append((["plan", f, "--json", "--commands", "--answers", "no"], "plan"))
        for f in examples + arms:
            status, _ = self.run(["plan", f, "--json", "--commands", "--answers", "no"], f)
            if status == 0:
                runs.append((["plan", f, "--json", "--commands", "--answers", "no"], "commands"))
        runs.append((["plan", "examples/torras.yaml", "--json", "--max-steps", "1"], "plan"))
        runs.append((["plan", "examples/torras.yaml", "--json", "--search", "chronological"], "plan"))
        for after in range(0, 4):
            runs.append((["access", "examples/huber.yaml", "--json", "--after", str(after), "--feature", "part-a.a4"], "access"))
        runs.append((["access", "examples/huber.yaml", "--json", "--trace", "--after", "1", "--feature", "PART-A.A4"], "access"))
        runs.append((["access", "examples/arbib.yaml", "--json", "--after", "1", "--feature", "part-e.e3"], "access"))
        for f in extra:
            runs.append((["access", f, "--json", "--after", "0", "--feature", self.first_feature(f), "--answers", "no"], "access"))
        # Bad input and usage errors: the error document.
        for f in self.files("tests/data/bad", (".yaml", ".json")):
            runs.append((["validate", f, "--json"], "error"))
        for f in self.files("tests/data/bad", (".yaml", ".json"))[::9]:
            runs.append((["plan", f, "--json"], "error"))
            runs.append((["solve", f, "--json"], "error"))
            runs.append((["access", f, "--json", "--after", "0", "--feature", "a.b"], "error"))
        runs.append((["plan", "examples/huber.yaml", "--json", "--answers", "maybe"], "error"))
        runs.append((["plan", "--json"], "error"))
        runs.append((["access", "examples/huber.yaml", "--json", "--after", "9", "--feature", "part-a.a4"], "error"))
        runs.append((["access", "examples/huber.yaml", "--json", "--after", "1", "--feature", "part-a.zz"], "error"))
        runs.append((["validate", "no-such-file.yaml", "--json"], "error"))
        # The simulated execution: runs with random and filed faults (assembled
        # after repairs, failed), the trials' rates, no plan to run, bad faults.
        for f in examples + extra:
            runs.append((["execute", f, "--json", "--answers", "no"], "execute"))
        for f in examples + ["tests/data/motion/cell.yaml"]:
            for seed in ("1", "2", "3"):
                runs.append((["execute", f, "--json", "--answers", "no", "--fault-rate", "0.3", "--seed", seed], "execute"))
            runs.append((["execute", f, "--json", "--answers", "no", "--fault-rate", "0.2", "--trials", "4"], "execute"))
        for f in self.files("tests/docs/faults", (".yaml",)):
            name = os.path.basename(f)
            target = "examples/torras.yaml" if name.startswith("torras") else "examples/huber.yaml"
            runs.append((["execute", target, "--json", "--answers", "no", "--faults", f],
                         "error" if name.startswith("no-such") else "execute"))
        runs.append((["execute", "examples/huber.yaml", "--json", "--fault-rate", "1.5"], "error"))
        return runs

    def first_feature(self, f):
        try:
            ws = read_workspace(self.path(f))
            for oname, o in ws["objects"].items():
                for fname in (o.get("features") or {}):
                    return "%s.%s" % (oname, fname)
        except Exception:  # noqa: BLE001
            pass
        return "a.b"

    def check_outputs(self):
        for args, kind in self.outputs():
            what = "tenon " + " ".join(args)
            if kind == "error":
                status, document = self.run(args, what)
                if document is None:
                    continue
                if status != 2:
                    self.fail(what, "bad input gives exit %d, not 2" % status)
                self.expect_valid("error", document, what)
            else:
                self.check_document(args, kind)
        # Standard input is a workspace as a file is.
        with open(self.path("examples", "arbib.yaml"), "rb") as f:
            text = f.read()
        proc = subprocess.run([self.tenon, "plan", "-", "--json"], cwd=self.source, input=text,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300)
        self.checked += 1
        try:
            self.expect_valid("plan", json.loads(proc.stdout.decode("utf-8")), "tenon plan - --json")
        except ValueError as e:
            self.fail("tenon plan - --json", "stdout is not JSON: %s" % e)

    # ------------------------------------------------------------------ renames
    def renamed(self, document, skip):
        """Every copy of `document` with one object key renamed, except keys
        inside a subtree whose key is in `skip` (free-form data)."""
        out = []

        # Each field of each kind of object once: the same key among the
        # same siblings at the same place of another list element is skipped.
        tried = set()

        def walk(node, path):
            if isinstance(node, dict):
                for k in list(node):
                    if isinstance(k, str) and k.startswith("x-"):
                        continue
                    shape = (tuple("*" if isinstance(s, int) else s for s in path), k, tuple(sorted(node)))
                    if shape not in tried:
                        tried.add(shape)
                        out.append(path + [k])
                    if k not in skip:
                        walk(node[k], path + [k])
            elif isinstance(node, list):
                for i, v in enumerate(node):
                    walk(v, path + [i])

        walk(document, [])
        for p in out:
            mutated = copy.deepcopy(document)
            parent = mutated
            for step in p[:-1]:
                parent = parent[step]
            key = p[-1]
            # A space is in no name and no field: a renamed field, and an
            # object or feature given a name that is no name, are both wrong.
            parent["renamed " + key] = parent.pop(key)
            yield "/".join(str(s) for s in p), mutated

    def check_renames(self):
        count = 0
        for f in self.files("examples", (".yaml", ".json")):
            document = read_workspace(self.path(f))
            for where, mutated in self.renamed(document, {"details"}):
                count += 1
                if not self.rejects("workspace", mutated):
                    self.fail(f, "workspace.schema.json accepts it with /%s renamed" % where)
        seen = set()
        errors = 0
        for args, kind in self.outputs():
            if kind == "error":
                errors += 1  # one shape: a few documents are enough
                if errors > 3:
                    continue
            status, document = self.run(args, "tenon " + " ".join(args))
            if document is None:
                continue
            kind = "error" if status == 2 else kind
            key = (kind, json.dumps(sorted_keys(document)))
            if key in seen:
                continue
            seen.add(key)
            for where, mutated in self.renamed(document, {"details"}):
                count += 1
                if not self.rejects(kind, mutated):
                    self.fail("tenon " + " ".join(args), "%s.schema.json accepts it with /%s renamed" % (kind, where))
        self.checked += count
        if count < 500:
            self.fail("renames", "only %d renamed fields tried" % count)

    # ---------------------------------------------------------- self-contained
    def check_self_contained(self):
        # The folder beside the repository, as the sources would name it.
        pattern = re.compile(r"\.\./" + "shared" + r"|\b" + "shared" + r"/(spec|notes|seed|repro|hooks)\b")
        skip_dirs = {".git", "node_modules", "__pycache__"}
        for dirpath, dirnames, names in os.walk(self.source):
            rel = os.path.relpath(dirpath, self.source)
            top = rel.split(os.sep)[0]
            dirnames[:] = [d for d in dirnames if d not in skip_dirs and not (rel == "." and d.startswith("build"))]
            if top.startswith("build"):
                continue
            for n in names:
                p = os.path.join(dirpath, n)
                try:
                    with open(p, "rb") as f:
                        data = f.read(2_000_000)
                except OSError:
                    continue
                if b"\0" in data[:4096]:
                    continue
                text = data.decode("utf-8", "replace")
                self.checked += 1
                for i, line in enumerate(text.splitlines(), 1):
                    if pattern.search(line):
                        self.fail("%s:%d" % (os.path.relpath(p, self.source), i),
                                  "refers to a folder outside the repository: %s" % line.strip()[:160])


def sorted_keys(x):
    """The shape of a document (its keys, not its values), to try each shape once."""
    if isinstance(x, dict):
        return {k: sorted_keys(v) for k, v in sorted(x.items())}
    if isinstance(x, list):
        return [sorted_keys(v) for v in x[:2]]
    return type(x).__name__


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("check", choices=["workspaces", "outputs", "renames", "self-contained"])
    parser.add_argument("--source", required=True, help="the source tree")
    parser.add_argument("--tenon", help="the tenon command")
    a = parser.parse_args()
    checker = Checker(os.path.abspath(a.source), a.tenon and os.path.abspath(a.tenon))
    {"workspaces": checker.check_workspaces, "outputs": checker.check_outputs,
     "renames": checker.check_renames, "self-contained": checker.check_self_contained}[a.check]()
    for line in checker.failures:
        print("FAIL " + line)
    print("%s: %d checked, %d failures" % (a.check, checker.checked, len(checker.failures)))
    return 1 if checker.failures or checker.checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
