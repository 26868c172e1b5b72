"""pint's parsed definitions kept in the cache folder give the same registry."""

from brakelab import units


def test_cached_registry_converts_as_the_parsed_one(tmp_path, monkeypatch):
    monkeypatch.setenv("BRAKELAB_CACHE", "off")
    parsed = units.registry.__wrapped__()
    monkeypatch.setenv("BRAKELAB_CACHE", str(tmp_path))
    first = units.registry.__wrapped__()  # parses, then writes pint's cache
    assert any((tmp_path / "pint").iterdir())
    kept = units.registry.__wrapped__()  # loads it
    for value, unit, to in (
        (1.0, "mm", "m"),
        (3000.0, "rpm", "rad/s"),
        (2.0, "N*m", "J"),
        (20.0, "degC", "K"),
        (1.5, "kgf", "N"),
    ):
        want = parsed.Quantity(value, unit).to(to).magnitude
        assert first.Quantity(value, unit).to(to).magnitude == want
        assert kept.Quantity(value, unit).to(to).magnitude == want
    assert str(kept.Quantity(1.0, "N*m").units) == str(parsed.Quantity(1.0, "N*m").units)
