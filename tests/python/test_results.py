"""Campaign results from Python: results.jsonl through the one reader (its torn-line policy) and
the summary's aggregates."""
import json
import math

import pytest

import graspsim


def test_campaign_results_and_their_statistics(trials, tmp_path):
    cli, _, _ = trials
    dropped = dict(cli, trial=cli["trial"] + "-b", outcome="object_dropped")
    with open(tmp_path / "results.jsonl", "w") as f:
        f.write(json.dumps(cli) + "\n" + json.dumps(dropped) + "\n" + '{"trial": "torn')
    read = graspsim.read_campaign_results(str(tmp_path))
    assert [r["trial"] for r in read["results"]] == [cli["trial"], dropped["trial"]]
    assert read["torn_last_line"]  # the torn last line is skipped and reported
    stats = graspsim.result_statistics(read["results"])
    assert stats["trials"] == 2
    assert stats["outcomes"]["object_dropped"] == 1
    succeeded = cli["outcome"] == "success"
    assert stats["successes"] == (1 if succeeded else 0)
    assert stats["success_rate"] == pytest.approx(stats["successes"] / 2)
    if succeeded and cli["quality"]["f"] > 0:
        # QF = sqrt(mean f^-2) over the successes: with one success, 1/f of its own f.
        assert stats["after_hold"]["qf"] == pytest.approx(1 / cli["quality"]["f"])
        assert stats["end_of_closing"]["qf"] == pytest.approx(1 / cli["quality_before_lift"]["f"])
    else:
        assert math.isnan(stats["after_hold"]["qf"]) or stats["successes"] == 1


def test_a_bad_line_names_the_file_and_line(tmp_path):
    (tmp_path / "results.jsonl").write_text('{"trial": "a", "outcome": "no_such_outcome"}\n{}\n')
    with pytest.raises(graspsim.InputError, match=r"results\.jsonl:1"):
        graspsim.read_campaign_results(str(tmp_path))
