"""research.variants: the nominal bench with one thing changed."""

import pytest

from labbench.scenario import load_profile
from research.variants import VARIANTS, main, scenario_for, summary_lines


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_each_variant_changes_only_its_own_keys_of_the_nominal_bench(variant):
    nominal = load_profile("nominal")
    changed = scenario_for(variant, 905)
    assert changed.master_seed == 905
    for table, keys in VARIANTS[variant].items():
        for key, value in keys.items():
            assert getattr(changed.section(table), key) == value
            assert getattr(nominal.section(table), key) != value


def test_an_unknown_variant_names_the_variants(capsys):
    with pytest.raises(SystemExit):
        main(["--variants", "LEDs 9 cd"])
    err = capsys.readouterr().err
    assert "LEDs 9 cd" in err and "mains 100 Hz" in err


def test_a_summary_names_each_failure_with_its_point():
    rows = [{"variant": "beam 8 deg", "master_seed": 900, "azimuth_deg": 10.0, "elevation_deg": 5.0,
             "success": True, "failures": [], "search_s": 20.0, "hand_error_in": 0.05},
            {"variant": "beam 8 deg", "master_seed": 901, "azimuth_deg": -40.25, "elevation_deg": 50.0,
             "success": False, "failures": ["hand 0.412 in off (limit 0.3)"], "search_s": 30.0,
             "hand_error_in": 0.412}]
    lines = summary_lines("beam 8 deg", rows)
    assert lines[0].split()[:4] == ["beam", "8", "deg", "1/2"]
    assert "worst  30.0 s" in lines[0] and "hand worst 0.41 in" in lines[0]
    assert lines[1].strip() == ("failed at azimuth -40.2, elevation 50.0 (seed 901): "
                                "hand 0.412 in off (limit 0.3)")
