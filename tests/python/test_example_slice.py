"""examples/python/sigma_min_slice.py: it writes its picture, and its numeric heat map agrees with
the exact curves it draws (the SVD of the module's batched Jacobian against the factors of
analyze(), two independent computations): wherever sigma_min/sigma_max < 1e-3 on the grid, some
factor of the slice is within 2 cm of zero, and the grid reaches a singular point."""
import importlib.util
import os
import pathlib

import numpy as np
import pytest

pytest.importorskip("matplotlib")

SOURCE = pathlib.Path(os.environ["SINGSCOPE_SOURCE_DIR"])


def test_the_slice_picture_and_the_exact_curves_agree(tmp_path):
    spec = importlib.util.spec_from_file_location("sigma_min_slice", SOURCE / "examples/python/sigma_min_slice.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    out = tmp_path / "slice.png"
    ratio, curves, values = example.main(str(out))
    assert out.stat().st_size > 10_000
    assert len(curves) == 2  # PUMA's elbow and shoulder factors
    nearest = np.min(np.abs(np.stack(values)), axis=0)
    assert ratio.min() < 1e-6
    near_singular = ratio < 1e-3
    assert near_singular.sum() > 0
    assert np.all(nearest[near_singular] < 0.02)
