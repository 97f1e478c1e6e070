"""The dissertation's Table 7 (SPEC section 7): ground-truth counts of its 20 ordered pairs."""

# (model, target): (exceeding, missing, unmoving), as printed in the dissertation.
TABLE_7 = {
    (1, 2): (2, 1, 2), (1, 3): (3, 2, 1), (1, 4): (3, 0, 0), (1, 5): (3, 3, 0),
    (2, 1): (1, 2, 2), (2, 3): (2, 2, 2), (2, 4): (0, 4, 0), (2, 5): (2, 4, 0),
    (3, 1): (2, 3, 1), (3, 2): (2, 2, 2), (3, 4): (0, 4, 0), (3, 5): (1, 2, 2),
    (4, 1): (3, 0, 0), (4, 2): (4, 0, 0), (4, 3): (4, 0, 0), (4, 5): (3, 0, 0),
    (5, 1): (3, 3, 0), (5, 2): (4, 3, 0), (5, 3): (2, 1, 2), (5, 4): (0, 3, 0),
}

SCENARIOS = (1, 2, 3, 4, 5)


def ordered_pairs(scenarios=SCENARIOS):
    """Every ordered (model, target) pair of distinct scenarios, in Table 7's order."""
    return [(m, t) for m in scenarios for t in scenarios if m != t]


def mismatches(counts):
    """[(pair, table_counts, our_counts)] where counts {pair: (exc, mis, unm)} differ from
    Table 7."""
    return [(pair, TABLE_7[pair], counts[pair]) for pair in sorted(TABLE_7)
            if tuple(counts[pair]) != TABLE_7[pair]]


def totals(counts):
    """(exceeding, missing, unmoving) summed over all pairs of counts."""
    return tuple(sum(c[k] for c in counts.values()) for k in range(3))
