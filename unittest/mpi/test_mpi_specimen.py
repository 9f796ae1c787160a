"""The same direct-tension and compression inputs on 1, 2 and 4 MPI ranks: identical broken-link
sets (IDs and mode) and final broken counts, and thermo equal to round-off before damage starts.
Only the order of force summation differs between rank counts (link arithmetic is tag-ordered,
so both owners of a cross-rank link compute the same bits). Tension before the peak agrees to
1e-9; the compressed simple-cubic test block is close to a buckling mode that amplifies the
1e-16 summation differences to ~1e-6 by step 2000 (measured), hence 1e-5 there. After cracking
the dynamics amplify round-off further, so only the discrete outcomes are compared, over the
peak and the first cracks (700 steps in tension, 3800 in compression): later in the post-peak regime a link close to
its rupture opening can break one step earlier or later, or in the other mode, on another rank
count (seen at 1000
steps), because the per-DE force sums are not order-independent (doc/developer.md)."""
import os

import numpy as np
import pytest
from demtest import EXAMPLES, read_local_dump, run_lmp, thermo_tables


def run_case(tmp_path, case, nprocs, steps):
    out = tmp_path / f"{case}{nprocs}"
    log = run_lmp(os.path.join(EXAMPLES, case, f"in.{case}"), cwd=os.path.join(EXAMPLES, case),
                  nprocs=nprocs, variables={"steps": steps, "out": str(out)},
                  log=str(tmp_path / f"log.{case}{nprocs}"))
    names, table = thermo_tables(log)[-1]
    breaks = read_local_dump(str(out) + ".breaks")
    breaks = {tuple(int(v) for v in row) for row in breaks} if len(breaks) else set()
    return names, table, breaks


@pytest.mark.parametrize("case,steps,prepeak,rtol",
                         [("tension", 700, 250, 1e-9), ("compression", 3800, 2000, 1e-5)])
def test_rank_independence(tmp_path, case, steps, prepeak, rtol):
    ref_names, ref, ref_breaks = run_case(tmp_path, case, 1, steps)
    assert len(ref_breaks) > 0, "the case must break links to be a test"
    for np_ in (2, 4):
        names, table, breaks = run_case(tmp_path, case, np_, steps)
        assert names == ref_names
        assert breaks == ref_breaks, f"{np_} ranks: broken-link set differs"
        pre = ref[:, 0] <= prepeak
        assert np.allclose(table[pre], ref[pre], rtol=rtol, atol=1e-12)
        # cumulative broken-link counts by mode at the end
        for col in ("c_links[4]", "c_links[5]"):
            k = names.index(col)
            assert table[-1, k] == ref[-1, k]
