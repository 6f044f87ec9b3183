# SPDX-License-Identifier: GPL-3.0-or-later
"""The sandbox for material programs: a static AST allow-list, then a restricted ``exec``.

This is matfarm's only ``exec``/``compile`` site. A program is untrusted text. It must be one
``import bpy`` (and optionally ``import math``) and one ``def shader_material(material)``; inside
it may create nodes and links, set sockets and attributes, use literals, arithmetic, conditions
and simple loops. Anything else is a :class:`PolicyViolation` before a line runs.

At run time the program sees only what :mod:`matfarm.materials.program_api` hands it (proxies
over its own material, never real ``bpy`` objects) and a small set of builtins. Time and memory
are limited from outside the Blender process by :mod:`matfarm.workers.supervisor`.
"""

from __future__ import annotations

import ast
import math
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from matfarm.errors import MatfarmError

PROGRAM_FILENAME = "<material-program>"
ENTRY_POINT = "shader_material"
MAX_SOURCE_BYTES = 256_000
MAX_RANGE = 100_000
MAX_POW_EXPONENT = 64
MAX_REPEAT = 100_000
MAX_PRINT_CHARS = 20_000

ALLOWED_IMPORTS = frozenset({"bpy", "math"})

SAFE_BUILTIN_NAMES = (
    "abs", "all", "any", "bool", "dict", "divmod", "enumerate", "float", "int", "len", "list",
    "max", "min", "reversed", "round", "sorted", "str", "sum", "tuple", "zip", "True", "False",
    "None",
)
FORBIDDEN_NAMES = frozenset({
    "eval", "exec", "compile", "open", "getattr", "setattr", "delattr", "hasattr", "globals",
    "locals", "vars", "dir", "type", "object", "super", "breakpoint", "help", "input",
    "memoryview", "exit", "quit", "classmethod", "staticmethod", "property", "bytearray",
    "bytes", "id", "hash", "iter", "next", "callable", "format", "repr", "ascii", "chr", "ord",
    "issubclass", "isinstance", "license", "credits", "copyright", "map", "filter",
})
FORBIDDEN_ATTRS = frozenset({
    "format", "format_map", "mro", "ops", "app", "utils", "context", "handlers", "texts",
    "libraries", "images", "filepath", "filepath_raw", "script", "bytecode", "driver_add",
    "driver_remove", "keyframe_insert", "keyframe_delete", "as_module", "save", "save_render",
    "pack", "unpack", "reload", "user_remap", "id_data", "bl_rna", "rna_type", "as_pointer",
    "path_resolve", "path_from_id", "scenes", "objects", "screens", "window_managers",
    "preferences", "msgbus", "timers", "gi_frame", "gi_code", "gi_yieldfrom", "f_globals",
    "f_locals", "f_builtins", "f_back", "f_code", "co_code", "co_consts", "tb_frame", "tb_next",
    "cr_frame", "cr_code", "ag_frame", "ag_code", "func_globals", "copy", "asset_mark",
    "asset_generate_preview", "foreach_get", "foreach_set", "users_scene", "library",
    "override_create", "make_local", "evaluated_get", "animation_data_create",
})

_ALLOWED_STMTS = (
    ast.Assign, ast.AugAssign, ast.AnnAssign, ast.Expr, ast.For, ast.While, ast.If, ast.Pass,
    ast.Break, ast.Continue, ast.Return, ast.Import, ast.ImportFrom, ast.Assert,
)
_ALLOWED_EXPRS = (
    ast.Name, ast.Constant, ast.Attribute, ast.Subscript, ast.Call, ast.BinOp, ast.UnaryOp,
    ast.BoolOp, ast.Compare, ast.IfExp, ast.List, ast.Tuple, ast.Dict, ast.Set, ast.Slice,
    ast.ListComp, ast.GeneratorExp, ast.comprehension, ast.keyword, ast.JoinedStr,
    ast.FormattedValue, ast.Load, ast.Store, ast.operator, ast.unaryop, ast.boolop, ast.cmpop,
    ast.expr_context, ast.alias, ast.arguments, ast.arg,
)


class PolicyViolation(MatfarmError):
    """The program breaks the sandbox policy; ``line`` is where (1-based), if known."""

    def __init__(self, message: str, line: int | None = None) -> None:
        super().__init__(message if line is None else f"line {line}: {message}")
        self.line = line
        self.detail = message


class ProgramSyntaxError(MatfarmError):
    """The program is not valid Python."""

    def __init__(self, message: str, line: int | None) -> None:
        super().__init__(message)
        self.line = line


class ProgramRuntimeError(MatfarmError):
    """The program raised while building its material; ``line`` is the program's line."""

    def __init__(self, message: str, line: int | None) -> None:
        super().__init__(message)
        self.line = line


@dataclass(frozen=True)
class CheckedProgram:
    """A program that passed the static policy, with its compiled code."""

    source: str
    """The program text as given."""
    code: Any = field(repr=False)
    """The compiled module code object."""
    imports: tuple[str, ...]
    """Modules the program imports (a subset of ``ALLOWED_IMPORTS``)."""


def check_program(source: str) -> CheckedProgram:
    """Parse and check ``source`` against the policy; raise PolicyViolation/ProgramSyntaxError."""
    if not isinstance(source, str):
        raise PolicyViolation("program must be text")
    if len(source.encode("utf-8", "replace")) > MAX_SOURCE_BYTES:
        raise PolicyViolation(f"program is larger than {MAX_SOURCE_BYTES} bytes")
    if "\x00" in source:
        raise PolicyViolation("program contains a NUL byte")
    try:
        tree = ast.parse(source, filename=PROGRAM_FILENAME)
    except SyntaxError as err:
        raise ProgramSyntaxError(f"{err.msg} (line {err.lineno})", err.lineno) from err
    except (ValueError, RecursionError, MemoryError) as err:
        raise PolicyViolation(f"program cannot be parsed: {type(err).__name__}") from err
    checker = _PolicyChecker()
    try:
        checker.check_module(tree)
        code = compile(tree, PROGRAM_FILENAME, "exec", dont_inherit=True)
    except RecursionError as err:
        raise PolicyViolation("program is nested too deeply to check") from err
    return CheckedProgram(source=source, code=code, imports=tuple(sorted(checker.imports)))


class _PolicyChecker:
    """Walks a module AST and raises on the first construct outside the allow-list."""

    def __init__(self) -> None:
        self.imports: set[str] = set()

    def check_module(self, tree: ast.Module) -> None:
        funcs = []
        for stmt in tree.body:
            if isinstance(stmt, (ast.Import, ast.ImportFrom)):
                self._check_import(stmt)
            elif isinstance(stmt, ast.FunctionDef):
                funcs.append(stmt)
            elif isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
                continue  # a docstring or stray literal
            else:
                raise PolicyViolation(
                    f"only imports and one '{ENTRY_POINT}' function are allowed at module level,"
                    f" found {type(stmt).__name__}", stmt.lineno)
        if len(funcs) != 1 or funcs[0].name != ENTRY_POINT:
            names = ", ".join(f.name for f in funcs) or "none"
            raise PolicyViolation(
                f"the program must define exactly one function '{ENTRY_POINT}' (found: {names})")
        self._check_function(funcs[0])

    def _check_import(self, stmt: ast.Import | ast.ImportFrom) -> None:
        if isinstance(stmt, ast.ImportFrom):
            mods = [stmt.module or ""]
            if stmt.level or any(a.name == "*" for a in stmt.names):
                raise PolicyViolation("relative and star imports are not allowed", stmt.lineno)
        else:
            mods = [a.name for a in stmt.names]
        for mod in mods:
            if mod not in ALLOWED_IMPORTS:
                raise PolicyViolation(f"import of '{mod}' is not allowed (only bpy, math)",
                                      stmt.lineno)
            self.imports.add(mod)
        if isinstance(stmt, ast.ImportFrom) and stmt.module == "bpy":
            raise PolicyViolation("'from bpy import ...' is not allowed; use 'import bpy'",
                                  stmt.lineno)
        for alias in stmt.names:
            self._check_name(alias.asname or alias.name.split(".")[0], stmt.lineno)

    def _check_function(self, fn: ast.FunctionDef) -> None:
        if fn.decorator_list:
            raise PolicyViolation("decorators are not allowed", fn.lineno)
        args = fn.args
        if (len(args.args) != 1 or args.vararg or args.kwarg or args.kwonlyargs
                or args.posonlyargs or args.defaults):
            raise PolicyViolation(f"'{ENTRY_POINT}' must take exactly one argument (material)",
                                  fn.lineno)
        self._check_name(args.args[0].arg, fn.lineno)
        for node in (args.args[0].annotation, fn.returns):
            if node is not None:
                self._walk(node)
        for stmt in fn.body:
            self._walk(stmt)

    def _walk(self, node: ast.AST) -> None:
        line = getattr(node, "lineno", None)
        if isinstance(node, ast.stmt) and not isinstance(node, _ALLOWED_STMTS):
            raise PolicyViolation(f"'{type(node).__name__}' statements are not allowed", line)
        if isinstance(node, ast.expr) and not isinstance(node, _ALLOWED_EXPRS):
            raise PolicyViolation(f"'{type(node).__name__}' expressions are not allowed", line)
        self._check_node(node, line)
        for child in ast.iter_child_nodes(node):
            self._walk(child)

    def _check_node(self, node: ast.AST, line: int | None) -> None:
        """The checks of one allowed statement or expression (its children aside)."""
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            self._check_import(node)
        elif isinstance(node, ast.Name):
            self._check_name(node.id, line)
        elif isinstance(node, ast.Attribute):
            self._check_attr(node.attr, line)
        elif isinstance(node, ast.arg):
            self._check_name(node.arg, line)
        elif isinstance(node, ast.keyword) and node.arg is None:
            raise PolicyViolation("'**' keyword unpacking is not allowed", line)
        elif isinstance(node, ast.FormattedValue) and (
                node.format_spec is not None or node.conversion != -1):
            raise PolicyViolation("format specs and !r/!s/!a in f-strings are not allowed", line)
        elif isinstance(node, ast.BinOp):
            self._check_binop(node)
        elif isinstance(node, ast.Constant) and isinstance(node.value, (bytes, complex)):
            raise PolicyViolation("bytes and complex literals are not allowed", line)

    @staticmethod
    def _check_name(name: str, line: int | None) -> None:
        if name.startswith("_"):
            raise PolicyViolation(f"names starting with '_' are not allowed ({name!r})", line)
        if name in FORBIDDEN_NAMES:
            raise PolicyViolation(f"'{name}' is not available to material programs", line)
        if name == ENTRY_POINT:
            raise PolicyViolation(f"'{ENTRY_POINT}' may not refer to itself", line)

    @staticmethod
    def _check_attr(attr: str, line: int | None) -> None:
        if attr.startswith("_"):
            raise PolicyViolation(f"attributes starting with '_' are not allowed (.{attr})", line)
        if attr in FORBIDDEN_ATTRS:
            raise PolicyViolation(f"'.{attr}' is not available to material programs", line)

    @staticmethod
    def _check_binop(node: ast.BinOp) -> None:
        right = node.right
        if isinstance(node.op, ast.Pow) and isinstance(right, (ast.Constant, ast.BinOp)):
            if not isinstance(right, ast.Constant) or (
                    isinstance(right.value, (int, float)) and abs(right.value) > MAX_POW_EXPONENT):
                raise PolicyViolation("exponent is too large or nested", node.lineno)
        if isinstance(node.op, ast.Mult):
            sides = (node.left, node.right)
            seq = any(isinstance(s, (ast.List, ast.Tuple, ast.JoinedStr))
                      or isinstance(s, ast.Constant) and isinstance(s.value, str) for s in sides)
            big = any(isinstance(s, ast.Constant) and isinstance(s.value, int)
                      and s.value > MAX_REPEAT or isinstance(s, ast.BinOp) for s in sides)
            if seq and big:
                raise PolicyViolation("sequence repetition is too large", node.lineno)


def _safe_range(*args: int) -> range:
    r = range(*args)
    if len(r) > MAX_RANGE:
        raise ProgramLimitError(f"range() of {len(r)} items exceeds the limit of {MAX_RANGE}")
    return r


def _safe_pow(base: Any, exp: Any, mod: Any = None) -> Any:
    if isinstance(exp, (int, float)) and abs(exp) > MAX_POW_EXPONENT and abs(base) > 1:
        raise ProgramLimitError("pow() exponent is too large")
    return pow(base, exp, mod) if mod is not None else pow(base, exp)


class ProgramLimitError(MatfarmError):
    """A sandbox resource limit (range size, print volume, node count...) was hit."""


class SafeMath:
    """The ``math`` module as a program sees it: its functions and constants, nothing else."""

    def __init__(self) -> None:
        for name in dir(math):
            if not name.startswith("_") and name not in {"pow", "factorial", "comb", "perm",
                                                         "prod", "lcm", "gcd", "isqrt"}:
                object.__setattr__(self, name, getattr(math, name))
        object.__setattr__(self, "pow", _safe_pow)

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("the math module is read-only")


def make_builtins(printer: Callable[[str], None], modules: Mapping[str, Any]) -> dict[str, Any]:
    """The builtins a program runs with; ``modules`` are what ``import`` may return."""
    import builtins

    safe = {name: getattr(builtins, name) for name in SAFE_BUILTIN_NAMES}
    safe["range"] = _safe_range
    safe["pow"] = _safe_pow

    def _print(*args: Any, **_: Any) -> None:
        printer(" ".join(str(a) for a in args))

    def _import(name: str, globals_: Any = None, locals_: Any = None, fromlist: Any = (),
                level: int = 0) -> Any:
        if level or name not in modules:
            raise PolicyViolation(f"import of '{name}' is not allowed")
        return modules[name]

    safe["print"] = _print
    safe["__import__"] = _import
    for exc in ("Exception", "ValueError", "TypeError", "KeyError", "IndexError"):
        safe[exc] = getattr(builtins, exc)
    return safe


def run_program(checked: CheckedProgram, material: Any, modules: Mapping[str, Any]) -> str:
    """Execute a checked program and call its ``shader_material(material)``.

    ``material`` and ``modules`` are the proxies the program may touch. Errors come back as
    :class:`ProgramRuntimeError` with the program's line number; sandbox refusals raised by the
    proxies stay :class:`PolicyViolation`. Returns what the program printed (truncated).
    """
    out: list[str] = []
    budget = [MAX_PRINT_CHARS]

    def _capture(text: str) -> None:
        if budget[0] > 0:
            out.append(text[: budget[0]])
        budget[0] -= len(text) + 1

    env: dict[str, Any] = {
        "__builtins__": make_builtins(_capture, modules),
        "__name__": "material_program",
    }
    try:
        exec(checked.code, env)  # noqa: S102 - the one exec site, on a checked program
        entry = env.get(ENTRY_POINT)
        if not callable(entry):
            raise ProgramRuntimeError(f"'{ENTRY_POINT}' is not defined", None)
        entry(material)
    except (PolicyViolation, ProgramRuntimeError):
        raise
    except ProgramLimitError as err:
        raise PolicyViolation(str(err), program_line(sys.exc_info()[2])) from err
    except RecursionError as err:
        raise ProgramRuntimeError("RecursionError: maximum recursion depth exceeded",
                                  program_line(err.__traceback__)) from err
    except MemoryError as err:
        raise ProgramRuntimeError("MemoryError: the program ran out of memory",
                                  program_line(err.__traceback__)) from err
    except Exception as err:  # the program's own error, reported with its line
        line = program_line(err.__traceback__)
        where = f" (line {line})" if line else ""
        raise ProgramRuntimeError(f"{type(err).__name__}: {err}{where}", line) from err
    return "\n".join(out)


def program_line(tb: Any) -> int | None:
    """The last line of the material program in a traceback, if any."""
    line = None
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == PROGRAM_FILENAME:
            line = tb.tb_lineno
        tb = tb.tb_next
    return line
