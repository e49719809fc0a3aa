"""Dialect check: does a file stay inside what QBasic 1.1 accepts?

Errors (QBasic 1.1 rejects these or lacks them; QBASIC11-FACTS.md sections 1-2):

* ``$INCLUDE`` and any metacommand other than ``$STATIC``/``$DYNAMIC``;
* QB64 metacommands written outside a comment (``$CONSOLE:ONLY``) and QB64's
  ``_`` keywords (``_DEST``, ``_LIMIT`` ...);
* ``_`` line continuation;
* lines over 255 characters, LF-only (or CR-only) line ends;
* non-ASCII characters outside strings and comments;
* identifiers over 40 characters;
* executable statements before a DECLARE;
* anything the parser refuses (COMMAND$, syntax errors, unmatched blocks ...).

Warnings (QBasic runs it, QB64 behaves differently or not at all, section 6):
DEF FN, ON ERROR RESUME NEXT, ON COM, FRE, TIME$ and DATE$ statements, and
names made of a keyword and a type suffix (``WINDOW%``: the help's INPUT
example has ``NAME$``, but QB64-PE 4.6 refuses ``WINDOW%``, ``LEN%``,
``PRINT%``, ``TIMER!`` and the like with "Name already in use").

Messages are ``FILE:LINE:COL: message`` (warnings say ``warning:``).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from . import ast as A
from .compiler import Compiler
from .errors import BasicSyntaxError, ExpressionTooComplex
from .lexer import KEYWORDS, SUFFIXES, split_lines, tokenize_line
from .parser import parse

MAX_LINE = 255
MAX_IDENTIFIER = 40
ALLOWED_METACOMMANDS = ("$STATIC", "$DYNAMIC")


@dataclass(frozen=True)
class Finding:
    file: str
    line: int
    col: int
    message: str
    warning: bool = False

    def __str__(self) -> str:
        kind = "warning: " if self.warning else ""
        return f"{self.file}:{self.line}:{self.col}: {kind}{self.message}"


def compile_check(tree: A.Program) -> None:
    """Compile the file as the emulator would, so that a clean file loads.

    Only an expression too deep to compile counts: a LIB module alone calls
    SUBs and uses TYPEs of other modules, so its other load-time complaints
    belong to the program it is built into, which the tests run.
    """
    try:
        Compiler(tree).compile()
    except ExpressionTooComplex:
        raise
    except BasicSyntaxError:
        pass


def lint_text(text: str, filename: str) -> list[Finding]:
    """Every finding for one file's text (decoded as latin-1)."""
    found: list[Finding] = []

    def err(line: int, col: int, msg: str) -> None:
        found.append(Finding(filename, line, col, msg))

    lines = split_lines(text)
    for number, (line, ending) in enumerate(lines, 1):
        if len(line) + len(ending) > MAX_LINE:
            err(number, MAX_LINE + 1, f"line longer than {MAX_LINE} characters")
        if ending in ("\n", "\r"):
            err(number, len(line) + 1, "line ends with LF only; QBasic files end lines with CR LF"
                if ending == "\n" else "line ends with CR only; QBasic files end lines with CR LF")
        check_tokens(line, number, err)
    bad_lines = {f.line for f in found}
    tree = None
    try:
        tree = parse(text, filename)
        compile_check(tree)
    except BasicSyntaxError as exc:
        if exc.line not in bad_lines:
            err(exc.line, exc.col, exc.message)
    if tree is not None:
        check_declare_order(tree, err)
        check_system_status(tree, err)
        for f in warnings(tree, filename):
            found.append(f)
    found.sort(key=lambda f: (f.line, f.col))
    return found


def check_tokens(line: str, number: int, err) -> None:
    tokens = tokenize_line(line, number)
    stripped = line.lstrip(" \t")
    if stripped.startswith("$"):
        err(number, len(line) - len(stripped) + 1,
            "QB64 metacommand outside a comment; QBasic 1.1 has none")
        return
    for k, tok in enumerate(tokens):
        if tok.kind == "BAD":
            if tok.text == "_":
                rest = [t for t in tokens[k + 1:] if t.kind not in ("EOL", "REM")]
                if not rest:
                    err(number, tok.col, "'_' line continuation is not supported by QBasic 1.1")
                else:
                    err(number, tok.col, "QB64 '_' keyword; QBasic 1.1 has no such word")
                return
            if ord(tok.text) > 127:
                err(number, tok.col, "non-ASCII character outside strings and comments")
                return
        elif tok.kind == "ID":
            if len(tok.text.rstrip("%&!#$")) > MAX_IDENTIFIER:
                err(number, tok.col, "Identifier too long (over 40 characters)")
        elif tok.kind == "REM":
            check_metacommand(tok, number, err)


def check_metacommand(tok, number: int, err) -> None:
    text = tok.text.lstrip(" \t")
    if not text.startswith("$"):
        return
    word = text.split(":")[0].split()[0].upper() if text.split() else "$"
    if word == "$INCLUDE":
        err(number, tok.col, "$INCLUDE is not available in QBasic 1.1")
    elif word not in ALLOWED_METACOMMANDS:
        err(number, tok.col, f"$Metacommand error: {word} is not a QBasic 1.1 metacommand")


_NOT_EXECUTABLE = (A.Rem, A.Label, A.DefType, A.Declare, A.Const, A.Data, A.TypeDef)


def check_declare_order(tree: A.Program, err) -> None:
    """QBasic: no executable statement may come before a DECLARE or COMMON."""
    first_exec = None
    for st in tree.main:
        is_common = isinstance(st, A.Dim) and st.keyword == "COMMON"
        if isinstance(st, A.Declare) or is_common:
            if first_exec is not None:
                word = "COMMON" if is_common else "DECLARE"
                err(st.line, st.col, f"{word} after executable statements "
                    f"(line {first_exec.line}); QBasic: Must precede executables")
                return
            continue
        executable = not isinstance(st, _NOT_EXECUTABLE)
        if isinstance(st, A.Dim) and not st.redim:
            executable = False
        if isinstance(st, A.Command) and st.keyword == "OPTION BASE":
            executable = False
        if executable and first_exec is None:
            first_exec = st


def check_system_status(tree: A.Program, err) -> None:
    """QBasic 1.1's SYSTEM takes no argument (its help shows plain SYSTEM);
    ``SYSTEM n`` is ours and QB64's, and would not load on the lab PC."""
    nodes = list(walk(tree.main)) + [n for p in tree.procedures for n in walk(p.body)]
    for n in nodes:
        if isinstance(n, A.End) and n.kind == "SYSTEM" and n.status is not None:
            err(n.line, n.col, "SYSTEM takes no exit status in QBasic 1.1")


def walk(node) -> Iterable:
    """Every statement and expression node below ``node``."""
    if isinstance(node, list):
        for x in node:
            yield from walk(x)
        return
    if isinstance(node, tuple):
        for x in node:
            yield from walk(x)
        return
    if not isinstance(node, A.Node):
        return
    yield node
    for value in vars(node).values():
        if isinstance(value, (list, tuple, A.Node)):
            yield from walk(value)


def warnings(tree: A.Program, filename: str) -> list[Finding]:
    out = []

    def warn(node, msg: str) -> None:
        out.append(Finding(filename, node.line, node.col, msg, True))

    nodes = list(walk(tree.main)) + [n for p in tree.procedures for n in walk(p.body)]
    for n in nodes:
        if isinstance(n, A.DefFn):
            warn(n, "DEF FN: QB64 does not support it; use a FUNCTION")
        elif isinstance(n, A.OnError) and n.resume_next:
            warn(n, "ON ERROR RESUME NEXT: QB64 does not support it")
        elif isinstance(n, A.OnEvent) and n.source == "COM":
            warn(n, "ON COM: QB64 does not implement it")
        elif isinstance(n, A.Builtin) and n.name == "FRE":
            warn(n, "FRE: QB64 does not support it")
        elif isinstance(n, A.Command) and n.keyword in ("TIME$", "DATE$"):
            warn(n, f"{n.keyword} statement sets the PC clock; QB64 ignores it")
        elif isinstance(n, (A.Name, A.DimItem)):
            check_keyword_name(n, n.name, warn)
    for p in tree.procedures:
        for param in p.params:
            check_keyword_name(param, param.name, warn)
    return out


def check_keyword_name(node, name: str, warn) -> None:
    """A variable or parameter named after a keyword plus a type suffix."""
    if len(name) > 1 and name[-1] in SUFFIXES and name[:-1] in KEYWORDS and name not in KEYWORDS:
        warn(node, f"{name}: a keyword with a type suffix; QB64-PE refuses it "
                   f"(Name already in use)")


def lint_file(path: str) -> list[Finding]:
    p = Path(path)
    try:
        text = p.read_bytes().decode("latin-1")
    except OSError as exc:
        return [Finding(path, 0, 0, f"cannot read: {exc.strerror}")]
    return lint_text(text, path)


def lint_main(paths: list[str], out=None) -> int:
    """Lint every file; print findings; 1 if any error, else 0."""
    out = out or sys.stdout
    errors = 0
    for path in paths:
        for f in lint_file(path):
            print(f, file=out)
            errors += not f.warning
    return 1 if errors else 0
