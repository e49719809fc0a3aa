"""research.bands: the design log's high, low and mid point sets."""

import pytest

from research.bands import main, points, rows_used


def test_each_set_is_21_points_with_the_design_logs_seeds():
    high, low = points("high"), points("low")
    assert len(high) == len(low) == 21
    assert high[0] == (300, -70, 50) and high[-1] == (320, 75, 60)
    assert low[0] == (400, -70, -20) and low[7] == (407, -70, -14)
    assert {el for _, _, el in high} == {50, 55, 60}


def test_the_mid_set_is_28_points_from_seed_500():
    mid = points("mid")
    assert len(mid) == 28
    assert mid[0] == (500, -70, 24) and mid[7] == (507, -70, 30) and mid[-1] == (527, 75, 42)


def test_an_unknown_set_names_the_sets(capsys):
    with pytest.raises(SystemExit):
        main(["--sets", "middle"])
    assert "high, low, mid" in capsys.readouterr().err


def test_rows_used_is_the_last_row_the_search_went_to():
    transcript = ("Phase: first light: to row 1   Elapsed 0.0 s\n"
                  "Phase: first light: to row 3   Elapsed 40.1 s\nTARGET FOUND\n")
    assert rows_used(transcript) == 3
    assert rows_used("Robot on COM2: NO ANSWER\n") == 0


def test_bad_arguments_get_a_message_not_a_traceback(capsys):
    assert main(["--profiles", "no-such-profile", "--sets", "high"]) == 2
    assert "no-such-profile" in capsys.readouterr().err
