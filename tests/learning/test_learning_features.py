"""Pictures to features: safe loading, the real pretrained network, the colour-histogram
baseline, and the feature cache."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from homekb.learning.captions import OPENCLIPART_DIR, TUXPAINT_DIR
from homekb.learning.features import (ColourHistogram, EfficientNetLite2, FeatureCache, FeatureError, ResNet152, backbone_by_name, embed_files)
from homekb.learning.images import ImageError, load_image
from homekb.learning.scoring import cosine

TOOLS = TUXPAINT_DIR / "household" / "tools"
WRENCH = TOOLS / "wrench.png"
WRENCH2 = TOOLS / "wrench_adjustable.png"
SVG_WRENCH = OPENCLIPART_DIR / "tools" / "wrench_jarno_vasamaa_01.svg"


def _fruit() -> Path:
    found = sorted((TUXPAINT_DIR / "food" / "fruit").glob("*.png"))
    assert found, "tuxpaint-stamps-default missing: run scripts/setup.sh"
    return found[0]


def test_an_svg_is_drawn_and_cached_by_content(tmp_path):
    im = load_image(SVG_WRENCH, tmp_path)
    assert im.image.mode == "RGBA" and max(im.image.size) == 320
    assert (tmp_path / f"{im.sha256}.png").is_file()
    assert load_image(SVG_WRENCH, tmp_path).sha256 == im.sha256


@pytest.mark.parametrize("make, message", [
    (lambda p: p.write_text("root:x:0:0:root:/root:/bin/bash\n"), "not an image file"),
    (lambda p: p.write_bytes(b""), "empty"),
    (lambda p: p.write_bytes(b"\x89PNG\r\n\x1a\n" + b"\0" * 40), "not an image file|broken"),
    (lambda p: p.write_text("<svg xmlns='http://www.w3.org/2000/svg'><unclosed"), "not a drawable SVG"),
])
def test_bad_files_are_refused_clearly(tmp_path, make, message):
    path = tmp_path / ("bad.svg" if "SVG" in message else "bad.jpg")
    make(path)
    with pytest.raises(ImageError, match=message):
        load_image(path, tmp_path / "raster")


def test_oversized_and_missing_images_are_refused(tmp_path):
    big = tmp_path / "huge.png"
    Image.new("1", (9000, 6000)).save(big)  # 54 megapixels, a small file
    with pytest.raises(ImageError, match="too large"):
        load_image(big)
    with pytest.raises(ImageError, match="no such image"):
        load_image(tmp_path / "nope.jpg")
    tiny = tmp_path / "tiny.png"
    Image.new("RGB", (4, 4)).save(tiny)
    with pytest.raises(ImageError, match="too small"):
        load_image(tiny)


def test_the_pretrained_network_tells_a_wrench_from_fruit():
    net = EfficientNetLite2()
    ims = [load_image(p).image for p in (WRENCH, WRENCH2, _fruit())]
    f = net.embed(ims)
    assert f.shape == (3, 1280) and f.dtype == np.float32
    sims = cosine(f[0], f)
    assert sims[0] == pytest.approx(1.0, abs=1e-5)
    assert sims[1] > sims[2] + 0.1  # another wrench is much closer than a fruit


def test_the_colour_histogram_baseline():
    hist = ColourHistogram()
    red = Image.new("RGBA", (50, 50), (220, 20, 20, 255))
    dark_red = Image.new("RGBA", (50, 50), (200, 10, 10, 255))
    blue = Image.new("RGBA", (50, 50), (20, 20, 220, 255))
    clear_red = Image.new("RGBA", (50, 50), (220, 20, 20, 0))
    f = hist.embed([red, dark_red, blue])
    assert f.shape == (3, 512)
    s = cosine(f[0], f)
    assert s[1] > 0.99 and s[2] < 0.01
    # transparent pixels are ignored only when some are opaque
    assert cosine(hist.embed([clear_red])[0], f[:1])[0] > 0.99


def test_features_are_cached_by_content(tmp_path):
    cache = FeatureCache(tmp_path / "features", packs=None)   # not this machine's precomputed pack
    copy = tmp_path / "copy-of-wrench.png"
    copy.write_bytes(WRENCH.read_bytes())
    net = EfficientNetLite2()
    first = embed_files([str(WRENCH), str(SVG_WRENCH)], net, cache, tmp_path / "raster")
    assert first.computed == 2 and first.cached == 0
    again = embed_files([str(copy), str(SVG_WRENCH)], net, cache, tmp_path / "raster")
    assert again.computed == 0 and again.cached == 2  # same bytes, another path
    np.testing.assert_array_equal(again.vectors[str(copy)], first.vectors[str(WRENCH)])


def test_a_broken_corpus_image_is_skipped_not_fatal(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_text("nope")
    seen = []
    e = embed_files([str(WRENCH), str(bad)], ColourHistogram(), None,
                    progress=lambda *a: seen.append(a))
    assert str(WRENCH) in e.vectors and str(bad) in e.failed
    assert seen and seen[-1][0] == "features" and seen[-1][1] == seen[-1][2] == 2


def test_resnet152_is_used_only_where_present():
    try:
        import torchvision  # noqa: F401
    except ImportError:
        with pytest.raises(FeatureError, match="torchvision"):
            ResNet152().embed([load_image(WRENCH).image])
    else:  # pragma: no cover - not installed by setup
        pytest.skip("torchvision is installed here: its weights decide")
    assert backbone_by_name("colour-histogram").dim == 512
