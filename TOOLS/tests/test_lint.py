"""The dialect check (python -m qbasic lint)."""

from __future__ import annotations

from pathlib import Path

import pytest

from qbasic.lint import lint_main, lint_text

LISTINGS = Path(__file__).parent / "listings"


def messages(text: str) -> list[str]:
    return [str(f) for f in lint_text(text, "T.BAS")]


def crlf(*lines: str) -> str:
    return "".join(line + "\r\n" for line in lines)


def test_clean_program_has_no_findings() -> None:
    assert messages(crlf("DECLARE SUB s ()", "CLS", "CALL s", "SYSTEM",
                         "SUB s", "PRINT 1", "END SUB")) == []


@pytest.mark.parametrize("name", ["THICK.BAS", "CARTES.BAS", "ADTEST.BAS"])
def test_handout_listings_pass(name: str) -> None:
    text = (LISTINGS / name).read_bytes().decode("latin-1")
    assert messages(text) == []


@pytest.mark.parametrize("lines, expected", [
    (("'$INCLUDE: 'LIB.BAS'",), "T.BAS:1:1: $INCLUDE is not available in QBasic 1.1"),
    (("REM $FOO",), "T.BAS:1:1: $Metacommand error: $FOO is not a QBasic 1.1 metacommand"),
    (("$CONSOLE:ONLY",), "T.BAS:1:1: QB64 metacommand outside a comment; QBasic 1.1 has none"),
    (("_LIMIT 60",), "T.BAS:1:1: QB64 '_' keyword; QBasic 1.1 has no such word"),
    (("PRINT 1 + _", "2"), "T.BAS:1:11: '_' line continuation is not supported by QBasic 1.1"),
    (("x = 1 \xe9",), "T.BAS:1:7: non-ASCII character outside strings and comments"),
    (("A" * 41 + " = 1",), "T.BAS:1:1: Identifier too long (over 40 characters)"),
    (("PRINT COMMAND$",), "T.BAS:1:7: Feature unavailable: COMMAND$ is not part of QBasic 1.1"),
    (("PRINT \"" + "x" * 260 + "\"",), "T.BAS:1:256: line longer than 255 characters"),
    (("CLS", "DECLARE SUB s ()", "SUB s", "END SUB"),
     "T.BAS:2:1: DECLARE after executable statements (line 1); QBasic: Must precede executables"),
    (("IF 1 THEN",), "T.BAS:1:1: Block IF without END IF"),
])
def test_errors(lines, expected) -> None:
    assert expected in messages(crlf(*lines))


def test_string_and_comment_may_hold_anything() -> None:
    assert messages(crlf('PRINT "caf\xe9 _ $x" \' \xe9t\xe9 _', "REM $STATIC")) == []


def test_lf_only_line_ends_are_errors() -> None:
    assert messages("PRINT 1\nPRINT 2\r\n") == [
        "T.BAS:1:8: line ends with LF only; QBasic files end lines with CR LF"]


@pytest.mark.parametrize("line, word", [
    ("DEF FNa (x) = x", "DEF FN"), ("ON ERROR RESUME NEXT", "ON ERROR RESUME NEXT"),
    ("ON COM(2) GOSUB h", "ON COM"), ("PRINT FRE(0)", "FRE"), ('TIME$ = "10:00"', "TIME$"),
    ('DATE$ = "01-01-1995"', "DATE$"), ("window% = 3", "WINDOW%"), ("PRINT LEN% + 1", "LEN%"),
    ("DIM timer! AS SINGLE", "TIMER!")])
def test_warnings(line, word) -> None:
    found = lint_text(crlf(line, "h: RETURN"), "T.BAS")
    assert len(found) == 1 and found[0].warning and word in found[0].message
    assert str(found[0]).startswith(f"T.BAS:1:{found[0].col}: warning: ")


def test_a_keyword_suffixed_parameter_is_warned_about() -> None:
    """QB64-PE would not compile TSEEKER with SkEndPeak%'s parameter window%."""
    found = lint_text(crlf("DECLARE FUNCTION f% (window%)", "FUNCTION f% (window%)",
                           "f% = 1", "END FUNCTION"), "T.BAS")
    assert [f.warning for f in found] == [True] and "WINDOW%" in found[0].message
    assert found[0].line == 2


def test_keywords_and_suffixed_functions_are_not_names() -> None:
    """LEFT$ and TIMER are QBasic's own words, and count% is no keyword."""
    assert lint_text(crlf("count% = LEN(LEFT$(\"ab\", 1)) + TIMER"), "T.BAS") == []


def test_exit_status(tmp_path, capsys) -> None:
    good = tmp_path / "GOOD.BAS"
    good.write_bytes(b"PRINT 1\r\n")
    bad = tmp_path / "BAD.BAS"
    bad.write_bytes(b"PRINT 1\n")
    warn = tmp_path / "WARN.BAS"
    warn.write_bytes(b"PRINT FRE(0)\r\n")
    assert lint_main([str(good), str(warn)]) == 0
    assert lint_main([str(good), str(bad)]) == 1
    out = capsys.readouterr().out
    assert f"{bad}:1:8: line ends with LF only" in out
    assert lint_main([str(tmp_path / "MISSING.BAS")]) == 1


def test_system_with_an_exit_status_is_not_qbasic_11():
    from qbasic.lint import lint_text
    findings = [str(f) for f in lint_text("PRINT 1\r\nSYSTEM 1\r\n", "T.BAS")]
    assert findings == ["T.BAS:2:1: SYSTEM takes no exit status in QBasic 1.1"]
    assert lint_text("PRINT 1\r\nSYSTEM\r\n", "T.BAS") == []


def test_an_expression_too_deep_to_load_is_an_error() -> None:
    # 248 minus signs fit in a 255-character line but not in the emulator:
    # a file that lints clean must load.
    assert messages(crlf("x = " + "-" * 248 + "1")) == ["T.BAS:1:1: Expression too complex"]
    assert messages(crlf("x = " + "(" * 3000 + "1" + ")" * 3000)) == [
        "T.BAS:1:256: line longer than 255 characters"]


def test_a_module_calling_other_modules_still_lints_clean() -> None:
    # A LIB/ module uses SUBs and TYPEs defined in the others.
    assert messages(crlf("DECLARE SUB elsewhere ()", "DIM r AS OtherType",
                         "CALL elsewhere")) == []


def test_common_must_precede_executable_statements():
    from qbasic.lint import lint_text
    findings = [str(f) for f in lint_text("PRINT 1\r\nCOMMON SHARED a\r\n", "T.BAS")]
    assert findings == ["T.BAS:2:1: COMMON after executable statements (line 1); "
                        "QBasic: Must precede executables"]
    assert lint_text("COMMON SHARED a\r\nPRINT 1\r\n", "T.BAS") == []
