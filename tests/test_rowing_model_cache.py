"""The offline work kept: a boat's model, its power targets and a scenario's motion check, built once.

A second race of the same boat and plan in one process must reuse the model and the force levels found for its
targets, not build or solve them again; a second load of the same scenario file must not row its motion check
again, and a changed input must. These are checked by the caches' counters and by identity, not by wall time
(the benchmarks time them).
"""

from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import pytest

from boatsim.errors import InputError
from boatsim.io.scenario import load_scenario
from boatsim.rowing.assembly import rowing_model
from boatsim.rowing.model_cache import (
    MODEL_CACHE,
    MOTION_CHECK_CACHE,
    STEADY_STROKE_CACHE,
    ValueCache,
    boatsim_cache_directory,
    cache_size_limit,
    model_cache_directory,
)
from boatsim.rowing.race import race

SINGLE = Path(__file__).parents[1] / "scenarios" / "1x.toml"
"""The shipped single's scenario: a heavyweight sculler's power targets for start, settle and sprint."""


@pytest.fixture(scope="module")
def single():
    return load_scenario(SINGLE)


def counts() -> tuple[int, int, int]:
    """Models built, models read from disk, steady-stroke values computed in this process so far."""
    return MODEL_CACHE.builds, MODEL_CACHE.disk_reads, STEADY_STROKE_CACHE.computations


def test_second_race_of_a_power_plan_reuses_the_model_and_the_target_forces(single):
    first = race(single.boat, single.race, single.solver)
    before = counts()
    second = race(single.boat, single.race, single.solver)
    assert counts() == before
    # the same model and the same forces row the same race, to the last bit
    assert second.time == first.time
    assert [s["peak_force"] for s in second.segments] == [s["peak_force"] for s in first.segments]


def test_the_model_of_the_same_inputs_is_the_same_object(single):
    options = {"drive_fraction": single.race.segments[0].effective_drive_fraction, "stroke_rate": 0.6}
    model = rowing_model(single.boat, **options)
    assert rowing_model(single.boat, **options) is model
    lighter = dataclasses.replace(single.boat, hull_mass=single.boat.hull_mass - 1.0)
    builds = MODEL_CACHE.builds + MODEL_CACHE.disk_reads
    assert rowing_model(lighter, **options) is not model
    assert MODEL_CACHE.builds + MODEL_CACHE.disk_reads == builds + 1


def test_second_load_of_a_scenario_rows_no_motion_check_nor_target_search(single):
    checks, searches = MOTION_CHECK_CACHE.computations, STEADY_STROKE_CACHE.computations
    again = load_scenario(SINGLE)
    assert (MOTION_CHECK_CACHE.computations, STEADY_STROKE_CACHE.computations) == (checks, searches)
    assert again.race == single.race


def test_motion_check_is_kept_on_disk_across_processes(single):
    """A fresh process has an empty memory: the verdict of the first load is read from the disk file."""
    MOTION_CHECK_CACHE.clear_memory()
    STEADY_STROKE_CACHE.clear_memory()
    checks = MOTION_CHECK_CACHE.computations
    load_scenario(SINGLE)
    assert MOTION_CHECK_CACHE.computations == checks
    assert list(MOTION_CHECK_CACHE.directory.glob("*.json"))


def test_a_changed_crew_is_checked_again_and_then_kept(monkeypatch, tmp_path):
    """In an empty cache the first load of a crew 1.5 kg heavier rows its check; the second load does not."""
    monkeypatch.setenv("BOATSIM_CACHE", str(tmp_path / "cache"))
    MOTION_CHECK_CACHE.clear_memory()
    heavier = SINGLE.read_text().replace("body_mass = 94.0", "body_mass = 95.5")
    assert heavier != SINGLE.read_text()
    path = tmp_path / "1x_heavier.toml"
    path.write_text(heavier)
    checks = MOTION_CHECK_CACHE.computations
    load_scenario(path)
    assert MOTION_CHECK_CACHE.computations == checks + 1
    load_scenario(path)
    assert MOTION_CHECK_CACHE.computations == checks + 1
    assert len(list((tmp_path / "cache" / "motion-checks").glob("*.json"))) == 1


def test_cache_directories_follow_boatsim_cache(monkeypatch, tmp_path):
    monkeypatch.setenv("BOATSIM_CACHE", str(tmp_path))
    assert boatsim_cache_directory() == tmp_path
    assert model_cache_directory() == tmp_path / "rowing-models"
    assert MOTION_CHECK_CACHE.directory == tmp_path / "motion-checks"
    assert STEADY_STROKE_CACHE.directory == tmp_path / "steady-strokes"


def test_a_cache_directory_over_its_size_limit_drops_its_least_recently_used_files(tmp_path, monkeypatch):
    # each value's file is 1000 bytes: a limit of 3500 bytes keeps three; a read makes a file the most recent
    monkeypatch.setenv("BOATSIM_CACHE_MB", str(3500 / 2**20))
    cache = ValueCache(directory=tmp_path)

    def store(key: str) -> None:
        cache.get(key, lambda: "x" * 998)  # a JSON string of 998 characters and its two quotes
        time.sleep(0.05)  # the file system's clock may advance only every few milliseconds

    for key in ("a", "b", "c"):
        store(key)
    cache.clear_memory()
    assert cache.get("a", lambda: pytest.fail("the value is on disk")) == "x" * 998
    time.sleep(0.05)
    store("d")
    assert sorted(path.stem for path in tmp_path.iterdir()) == ["a", "c", "d"]
    assert sum(path.stat().st_size for path in tmp_path.iterdir()) == 3000


@pytest.mark.parametrize("text", ["0", "-5", "lots", "nan"])
def test_a_cache_size_limit_that_is_not_a_positive_number_is_refused_naming_the_variable(monkeypatch, text):
    monkeypatch.setenv("BOATSIM_CACHE_MB", text)
    with pytest.raises(InputError, match="BOATSIM_CACHE_MB"):
        cache_size_limit()


def test_a_cache_under_its_size_limit_lists_its_directory_once_not_at_every_write(tmp_path, monkeypatch):
    # listing thousands of files costs more than a steady stroke: the budget counts this process's writes
    import boatsim.rowing.model_cache as model_cache

    listings = []
    real_prune = model_cache.prune
    monkeypatch.setattr(model_cache, "prune", lambda *args: listings.append(args) or real_prune(*args))
    cache = ValueCache(directory=tmp_path)
    for key in range(10):
        cache.get(str(key), lambda key=key: key)
    assert len(listings) == 1
    assert len(list(tmp_path.iterdir())) == 10
