"""The matching rule and the TP/FP/TN/FN scoring (issue 5 section 2), as pure functions.

Per class (exceeding, missing) of one pair:
- a detected cluster is a TP for a ground-truth change of the same kind if the cluster's centre
  lies inside the change's box grown by ``margin_m`` (one voxel) on every side; each change is
  matched at most once, each cluster at most once (maximum matching, so the count does not depend
  on the order of the clusters);
- a cluster matching no change is an FP (a second cluster inside an already matched box too),
  unless its centre lies in an ``ignored`` box (ambiguous truth: neither right nor wrong);
- an unmoving object whose box no cluster of that class overlaps (volume > 0) is a TN;
- a change with no cluster is an FN.
TPR = TP / (TP + FN), FPR = FP / (FP + TN); None when the denominator is 0.
"""
from dataclasses import dataclass, field

import numpy as np

from .geometry import KINDS


@dataclass
class Match:
    """A TP: which cluster matched which box, and how far off it was."""

    box_id: str
    cluster_index: int
    center_error_m: float          # |reported centre - box centre|
    bounds_center_error_m: float   # |centre of the cluster bounds - box centre|
    volume_m3: float               # reported cluster volume
    box_volume_m3: float


@dataclass
class ClassScore:
    """Counts of one class, for one pair or summed over many."""

    tp: int = 0
    fp: int = 0
    tn: int = 0
    fn: int = 0
    matches: list = field(default_factory=list)

    @property
    def tpr(self):
        """TP / (TP + FN), or None without any change."""
        return self.tp / (self.tp + self.fn) if self.tp + self.fn else None

    @property
    def fpr(self):
        """FP / (FP + TN), or None without negatives."""
        return self.fp / (self.fp + self.tn) if self.fp + self.tn else None

    def __add__(self, other):
        return ClassScore(self.tp + other.tp, self.fp + other.fp, self.tn + other.tn,
                          self.fn + other.fn, self.matches + other.matches)

    def as_dict(self):
        """Counts, rates and centre-error medians, for JSON."""
        centre = [m.center_error_m for m in self.matches]
        bounds = [m.bounds_center_error_m for m in self.matches]
        return {"tp": self.tp, "fp": self.fp, "tn": self.tn, "fn": self.fn,
                "tpr": self.tpr, "fpr": self.fpr,
                "center_error_median_m": float(np.median(centre)) if centre else None,
                "bounds_center_error_median_m": float(np.median(bounds)) if bounds else None}


def _candidates(changes, clusters, margin_m):
    """For each cluster index, the indices of the changes whose grown box holds its centre."""
    return [[j for j, box in enumerate(changes) if box.contains(c.center, margin_m)]
            for c in clusters]


def _max_matching(candidates, n_changes):
    """Maximum bipartite matching (Kuhn's augmenting paths). Returns {cluster: change}."""
    owner = [None] * n_changes   # change index -> cluster index

    def augment(i, seen):
        for j in candidates[i]:
            if j in seen:
                continue
            seen.add(j)
            if owner[j] is None or augment(owner[j], seen):
                owner[j] = i
                return True
        return False

    for i in range(len(candidates)):
        augment(i, set())
    return {i: j for j, i in enumerate(owner) if i is not None}


def counted_clusters(changes, clusters, margin_m, ignored):
    """The clusters the one-to-one rule counts: all but the unmatched ones centred in an ignored
    box. Matching the subset gives the same number of matches (it keeps a maximum matching)."""
    matched = _max_matching(_candidates(changes, clusters, margin_m), len(changes))
    return [c for i, c in enumerate(clusters)
            if i in matched or not any(b.contains(c.center, margin_m) for b in ignored)]


def score_class(changes, unmoving, clusters, margin_m, ignored=()):
    """ClassScore of one class of one pair.

    changes: list of Box (ground-truth changes of this kind); unmoving: list of Box; clusters:
    list of Detection of this kind; margin_m: how much each box is grown for matching [m];
    ignored: boxes of ambiguous truth. Every cluster may match a change (a cluster centred on a
    change is right even where an ambiguous object's box overlaps that change's); of the rest,
    those centred in an ignored box are neither FP nor counted against a TN.
    """
    if margin_m < 0:
        raise ValueError(f"margin_m must be >= 0, got {margin_m}")
    clusters = counted_clusters(changes, clusters, margin_m, ignored)
    matched = _max_matching(_candidates(changes, clusters, margin_m), len(changes))
    score = ClassScore()
    for i, j in sorted(matched.items()):
        c, box = clusters[i], changes[j]
        score.matches.append(Match(
            box.id, i, float(np.linalg.norm(np.asarray(c.center) - box.center)),
            float(np.linalg.norm(c.bounds_center - box.center)), c.volume_m3, box.volume_m3))
    score.tp = len(matched)
    score.fn = len(changes) - score.tp
    score.fp = len(clusters) - score.tp
    score.tn = sum(1 for box in unmoving
                   if not any(box.overlaps(c) for c in clusters))
    return score


def score_pair(truth, detections, margin_m, kinds=KINDS):
    """{kind: ClassScore} of one pair. truth: truth.PairTruth; detections: list of Detection."""
    return {kind: score_class(truth.changes(kind), truth.unmoving,
                              [d for d in detections if d.kind == kind], margin_m)
            for kind in kinds}


def total(scores):
    """Sum of ClassScores (an empty list gives zeros)."""
    out = ClassScore()
    for s in scores:
        out = out + s
    return out


COVERAGE_FOUND = 0.3


def score_class_coverage(changes, unmoving, clusters, margin_m, found=COVERAGE_FOUND, ignored=()):
    """ClassScore of one class of one pair under the object-coverage rule (issue 14).

    A change is found (TP) when one cluster's bounds cover >= ``found`` of its box, so objects
    that touch and change together may honestly share one cluster; otherwise it is an FN. A
    cluster is an FP only if it touches (bounds within ``margin_m``) no change of its class and
    none of the ``ignored`` boxes (ambiguous truth: neither right nor wrong). An unmoving object
    that no FP cluster overlaps is a TN (the cluster of a changed neighbour may touch it).
    """
    if margin_m < 0:
        raise ValueError(f"margin_m must be >= 0, got {margin_m}")
    score = ClassScore()
    for box in changes:
        best = max(((box.coverage(c), i) for i, c in enumerate(clusters)),
                   default=(0.0, None))
        if best[0] >= found:
            c = clusters[best[1]]
            score.tp += 1
            score.matches.append(Match(
                box.id, best[1], float(np.linalg.norm(np.asarray(c.center) - box.center)),
                float(np.linalg.norm(c.bounds_center - box.center)), c.volume_m3, box.volume_m3))
        else:
            score.fn += 1
    accounted = list(changes) + list(ignored)
    strays = [c for c in clusters if not any(b.touches(c, margin_m) for b in accounted)]
    score.fp = len(strays)
    score.tn = sum(1 for box in unmoving if not any(box.overlaps(c) for c in strays))
    return score


RULES = ("one-to-one", "coverage")


def score_pair_rule(truth, detections, margin_m, rule="one-to-one", kinds=KINDS):
    """{kind: ClassScore} of one pair under the named matching rule (RULES).

    Objects of ambiguous truth (truth.ambiguous, real data): one-to-one leaves uncounted the
    unmatched clusters whose centre lies in one; coverage, the clusters that touch one."""
    ambiguous = list(getattr(truth, "ambiguous", ()))
    out = {}
    for kind in kinds:
        clusters = [d for d in detections if d.kind == kind]
        if rule == "coverage":
            out[kind] = score_class_coverage(truth.changes(kind), truth.unmoving, clusters,
                                             margin_m, ignored=ambiguous)
        elif rule == "one-to-one":
            out[kind] = score_class(truth.changes(kind), truth.unmoving, clusters, margin_m,
                                    ignored=ambiguous)
        else:
            raise ValueError(f"unknown matching rule {rule!r}; one of {RULES}")
    return out
