"""Tenon from Python: load a workspace, plan, solve, check access, refine to
robot commands (python/README.md).

    import tenon
    ws = tenon.load("examples/huber.yaml")
    result = tenon.plan(ws)
    result.status            # "planned"
    result.sequence          # task numbers from 1, as `tenon plan` prints them

Poses are numpy arrays: a 4x4 homogeneous ``matrix``, a ``position`` and a
``quaternion`` (w, x, y, z). Bad input raises :class:`InputError`, whose
``diagnostics`` name every problem with its file, line and column.
"""

import json as _json
from dataclasses import dataclass as _dataclass

import numpy as _np

from . import _tenon

__all__ = ["InputError", "Diagnostic", "Workspace", "Problem", "load", "loads", "plan", "solve",
           "access", "commands", "Result", "pose"]

_RawInputError = _tenon.InputError


@_dataclass(frozen=True)
class Diagnostic:
    """One problem in the input: where (line and column 0 when unknown) and what."""
    file: str
    line: int
    column: int
    message: str

    def __str__(self):
        where = self.file
        if self.line:
            where += f":{self.line}:{self.column}"
        return f"{where}: {self.message}" if where else self.message


class InputError(ValueError):
    """Bad input: a workspace file or text, or a value passed to the API.

    ``diagnostics`` is the list of every :class:`Diagnostic` found."""

    def __init__(self, message, diagnostics=()):
        super().__init__(message)
        self.diagnostics = list(diagnostics)


def _call(function, *args, **kwargs):
    """Runs a call into the compiled core; its InputError becomes ours."""
    try:
        return function(*args, **kwargs)
    except _RawInputError as e:
        diagnostics = [Diagnostic(*d) for d in getattr(e, "diagnostics", [])]
        raise InputError(str(e), diagnostics) from None


class Result(dict):
    """A plain dict whose keys read as attributes too (``r.status``)."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


class Workspace:
    """A loaded workspace (from :func:`load` or :func:`loads`)."""

    def __init__(self, handle):
        self._handle = handle
        summary = handle.summary()
        self.file = summary["file"]
        self.units = summary["units"]
        self.objects = [Result(o) for o in summary["objects"]]
        self.tasks = summary["tasks"]

    def __repr__(self):
        return f"<tenon.Workspace {self.file!r}: {len(self.objects)} objects, {len(self.tasks)} tasks>"


def load(path):
    """Reads and checks the workspace file at ``path`` (YAML or JSON)."""
    return Workspace(_call(_tenon.load, str(path)))


def loads(text, file="<string>", base_dir="."):
    """Parses workspace text; ``file`` names it in diagnostics, mesh paths
    are resolved against ``base_dir``."""
    return Workspace(_call(_tenon.loads, text, file, str(base_dir)))


def _plan_args(answers, search, geometry, max_steps, trace):
    args = _tenon.PlanArgs()
    if answers is not None and answers not in ("yes", "no"):
        raise InputError(f"answers: {answers!r} is not 'yes', 'no' or None",
                         [Diagnostic("", 0, 0, f"answers: {answers!r} is not 'yes', 'no' or None")])
    args.answers = answers
    args.search = search
    args.geometry = bool(geometry)
    args.max_steps = int(max_steps)
    args.trace = bool(trace)
    return args


def _workspace(ws):
    if not isinstance(ws, Workspace):
        raise TypeError(f"expected a tenon.Workspace, got {type(ws).__name__}")
    return ws._handle


def plan(ws, answers=None, search="fast", geometry=True, max_steps=0, trace=False, commands=False):
    """Plans the workspace's tasks, as ``tenon plan --json`` does.

    ``answers``: None (questions the geometry cannot decide stay
    undecided), "yes" or "no". ``search``: "fast" or "chronological".
    With ``commands``, ``steps`` holds each step's robot commands (the
    ``steps`` of ``tenon plan --commands --json``). Returns a :class:`Result`
    with ``status`` ("planned", "infeasible", "undecided"), ``sequence``
    (task numbers from 1), ``goals``, ``questions``, ``explanation``,
    ``search``, ``trace``."""
    raw = _call(_tenon.plan, _workspace(ws), _plan_args(answers, search, geometry, max_steps, trace), bool(commands))
    result = Result(raw)
    result["goals"] = [Result(g) for g in raw["goals"]]
    if "steps_json" in result:
        result["steps"] = _json.loads(result.pop("steps_json"))
    return result


def commands(ws, **plan_options):
    """The robot commands of the workspace's plan: a list of steps (the
    ``steps`` of ``tenon plan --commands --json``). Raises RuntimeError when
    there is no plan or it cannot be refined, with the reason."""
    result = plan(ws, commands=True, **plan_options)
    if "steps" not in result:
        raise RuntimeError(result.get("commands_failure") or result.explanation)
    return result.steps


def access(ws, after, feature, answers=None, search="fast", geometry=True, max_steps=0):
    """Whether ``feature`` ("OBJECT.FEATURE") is accessible after ``after``
    steps of the plan, as ``tenon access --json`` says: ``status``
    ("answered", or the plan's status), ``accessible`` (None without a
    verdict), ``blocked_by``, ``explanation``."""
    return Result(_call(_tenon.access, _workspace(ws), int(after), str(feature),
                        _plan_args(answers, search, geometry, max_steps, False)))


def _pose_result(raw):
    result = Result(raw)
    result["poses"] = {name: Result(p) for name, p in raw["poses"].items()}
    return result


class Problem:
    """A spatial-relation problem built in Python and solved by :func:`solve`.

        p = tenon.Problem()
        block = p.add_body("block", fixed=True)
        peg = p.add_body("peg", pose=tenon.pose(position=(0, 0, 50)))
        p.add_relation("fits", p.axis(peg, (0, 0, 0), (0, 0, -1)), p.axis(block, (0, 0, 10), (0, 0, 1)))
    """

    def __init__(self):
        self._problem = _tenon.Problem()

    def add_body(self, name, pose=None, fixed=False):
        """Adds a body (its starting pose, or where it stays when fixed) and
        returns its index."""
        matrix = _np.eye(4) if pose is None else _np.asarray(pose, dtype=float)
        if matrix.shape != (4, 4):
            raise InputError(f"body {name}: pose must be a 4x4 matrix, got shape {matrix.shape}",
                             [Diagnostic("", 0, 0, f"body {name}: pose must be a 4x4 matrix")])
        return _call(self._problem.add_body, str(name), matrix, bool(fixed))

    @staticmethod
    def _entity(kind, body, point, direction=(0, 0, 1), width=0.0):
        return _call(_tenon.make_entity, kind, int(body), _np.asarray(point, dtype=float),
                     _np.asarray(direction, dtype=float), float(width))

    def point(self, body, point):
        return self._entity("point", body, point)

    def axis(self, body, point, direction):
        return self._entity("axis", body, point, direction)

    def plane(self, body, point, normal):
        return self._entity("plane", body, point, normal)

    def thread(self, body, point, direction, width):
        return self._entity("thread", body, point, direction, width)

    def add_relation(self, predicate, *entities, offset=None, value=None, label=""):
        """Adds a relation (a predicate of the workspace format: against,
        fits, coplanar, ...) between entities; returns its index."""
        return _call(self._problem.add_relation, str(predicate), list(entities),
                     None if offset is None else float(offset), None if value is None else float(value), str(label))

    def __len__(self):
        return self._problem.relation_count()


def pose(position=(0, 0, 0), quaternion=(1, 0, 0, 0)):
    """A 4x4 homogeneous matrix from a position and a unit quaternion (w, x, y, z)."""
    w, x, y, z = (float(v) for v in quaternion)
    n = (w * w + x * x + y * y + z * z) ** 0.5
    w, x, y, z = w / n, x / n, y / n, z / n
    m = _np.eye(4)
    m[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    m[:3, 3] = position
    return m


def solve(problem):
    """Solves a workspace's relations (as ``tenon solve --json``) or a
    :class:`Problem`: ``status`` ("solved", "inconsistent", "undecided"),
    ``poses`` (per body: ``matrix``, ``position``, ``quaternion``), ``dof``,
    ``free_motions``, ``relations``, ``redundant``, ``conflicts``."""
    if isinstance(problem, Problem):
        return _pose_result(_call(_tenon.solve_problem, problem._problem))
    return _pose_result(_call(_tenon.solve_workspace, _workspace(problem)))
