#include "scene/bvh_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include "scene/errors.h"

namespace eclair {
namespace {

// One primitive as the builder moves it: its box, centroid and input index side by side, so the
// binning and partition passes read one contiguous array.
struct BuildRef {
    Aabb bounds;
    std::array<double, 3> centroid;  // indexed by axis without Vec3's switch
    std::uint32_t index;
};

struct Bin {
    Aabb bounds;
    std::uint32_t count = 0;
};

// Aabb::grow spelled out per component: the binning loop's hot path.
inline void growBox(Aabb& a, const Aabb& b) {
    a.min.x = std::min(a.min.x, b.min.x);
    a.min.y = std::min(a.min.y, b.min.y);
    a.min.z = std::min(a.min.z, b.min.z);
    a.max.x = std::max(a.max.x, b.max.x);
    a.max.y = std::max(a.max.y, b.max.y);
    a.max.z = std::max(a.max.z, b.max.z);
}

inline void growPoint(Aabb& a, const std::array<double, 3>& p) {
    a.min.x = std::min(a.min.x, p[0]);
    a.min.y = std::min(a.min.y, p[1]);
    a.min.z = std::min(a.min.z, p[2]);
    a.max.x = std::max(a.max.x, p[0]);
    a.max.y = std::max(a.max.y, p[1]);
    a.max.z = std::max(a.max.z, p[2]);
}

// A Vec3's component by axis 0, 1, 2.
inline double at(const Vec3& v, std::size_t axis) { return v[static_cast<glm::length_t>(axis)]; }

// Aabb::area without its emptiness test, for the sweeps, which skip empty sides by count.
inline double sweptArea(const Aabb& a) {
    const double x = a.max.x - a.min.x, y = a.max.y - a.min.y, z = a.max.z - a.min.z;
    return 2.0 * (x * y + y * z + z * x);
}

struct Split {
    int axis = -1;
    int bin = 0;          // primitives in bins [0, bin] go left
    double cost = 0.0;
};

// A range of refs with its boxes, known before it is built.
struct Range {
    std::size_t begin = 0, end = 0;
    Aabb bounds, centroids;
};

// Nodes of one subtree in depth-first order, interior references local to `nodes`.
struct Subtree {
    std::vector<BvhNode> nodes;
    std::size_t leaves = 0;
    int depth = 0;
    std::uint32_t maxLeafSize = 0;

    // Appends `other` (built with its root at local index 0) and returns its root's reference here.
    std::uint32_t splice(Subtree&& other, std::uint32_t otherRoot) {
        const auto base = static_cast<std::uint32_t>(nodes.size());
        for (BvhNode& n : other.nodes) {
            for (std::uint32_t& c : n.child) {
                if (c != gpu::kBvhEmptyChild && !gpu::bvhIsLeaf(c)) c += base;
            }
        }
        nodes.insert(nodes.end(), other.nodes.begin(), other.nodes.end());
        leaves += other.leaves;
        depth = std::max(depth, other.depth);
        maxLeafSize = std::max(maxLeafSize, other.maxLeafSize);
        return gpu::bvhIsLeaf(otherRoot) ? otherRoot : otherRoot + base;
    }
};

// Ranges at least this large may be built on another thread; smaller ones are not worth one.
constexpr std::size_t kParallelRange = 4096;

class Builder {
public:
    Builder(std::span<const Aabb> primitives, const BvhSettings& settings) : settings_(settings) {
        refs_.resize(primitives.size());
        for (std::size_t i = 0; i < primitives.size(); ++i) {
            const Vec3 c = primitives[i].centre();
            refs_[i] = {primitives[i], {c.x, c.y, c.z}, static_cast<std::uint32_t>(i)};
        }
        const unsigned threads = settings.threads ? settings.threads : std::max(1u, std::thread::hardware_concurrency());
        spareThreads_ = static_cast<int>(threads) - 1;
    }

    Bvh build() {
        Bvh bvh;
        if (refs_.empty()) return bvh;
        Range all{0, refs_.size(), {}, {}};
        for (const BuildRef& r : refs_) {
            all.bounds.grow(r.bounds);
            growPoint(all.centroids, r.centroid);
        }
        Subtree tree;
        const std::uint32_t root = buildRange(all, 0, tree);
        if (gpu::bvhIsLeaf(root)) {
            // A one-leaf tree still needs a root node: the leaf and an empty slot.
            tree.nodes.insert(tree.nodes.begin(), BvhNode{{all.bounds, Aabb{}}, {root, gpu::kBvhEmptyChild}});
        }
        bvh.nodes = std::move(tree.nodes);
        bvh.order.resize(refs_.size());
        for (std::size_t i = 0; i < refs_.size(); ++i) bvh.order[i] = refs_[i].index;
        BvhStats& s = bvh.stats;
        s.nodes = bvh.nodes.size();
        s.leaves = tree.leaves;
        s.depth = tree.depth;
        s.maxLeafSize = tree.maxLeafSize;
        s.meanLeafSize = double(refs_.size()) / double(tree.leaves);
        s.sahCost = sahCostOf(bvh.nodes, std::max(all.bounds.area(), 1e-300));
        return bvh;
    }

private:
    // C_trav sum(A_interior) + C_int sum(N A_leaf), over A_root, summed in node order.
    double sahCostOf(const std::vector<BvhNode>& nodes, double rootArea) const {
        double cost = 0.0;
        for (const BvhNode& n : nodes) {
            Aabb box = n.bounds[0];
            box.grow(n.bounds[1]);
            cost += settings_.traversalCost * box.area() / rootArea;
            for (std::size_t k = 0; k < 2; ++k) {
                if (n.child[k] == gpu::kBvhEmptyChild || !gpu::bvhIsLeaf(n.child[k])) continue;
                cost += settings_.intersectionCost * double(gpu::bvhLeafCount(n.child[k])) * n.bounds[k].area() /
                        rootArea;
            }
        }
        return cost;
    }

    // Builds `r` into `out` depth first; returns its reference in `out` (an interior node's index
    // or a leaf). The tree does not depend on which subtrees ran on other threads.
    std::uint32_t buildRange(const Range& r, int depth, Subtree& out) {
        const std::size_t count = r.end - r.begin;
        // This thread's bins: filled by bestSplit, read by partition, free again before the recursion.
        thread_local std::array<std::vector<Bin>, 3> bins;
        const double leafCost = settings_.intersectionCost * double(count);
        const Split split = count > 1 ? bestSplit(r, bins) : Split{};
        const bool leaf = count == 1 || (count <= settings_.maxLeafSize && (split.axis < 0 || split.cost >= leafCost));
        if (leaf) {
            ++out.leaves;
            out.depth = std::max(out.depth, depth);
            out.maxLeafSize = std::max(out.maxLeafSize, static_cast<std::uint32_t>(count));
            return gpu::bvhLeafRef(static_cast<std::uint32_t>(r.begin), static_cast<std::uint32_t>(count));
        }
        auto [left, right] = partition(r, split, bins);

        // Depth first: this node, then the whole left subtree, then the right.
        const auto index = static_cast<std::uint32_t>(out.nodes.size());
        out.nodes.emplace_back();
        std::uint32_t leftRef = 0, rightRef = 0;
        if (count >= kParallelRange && takeThread()) {
            Subtree leftTree, rightTree;
            // (`leftRange` by value: Clang 14, which builds the fuzzers, cannot capture a structured binding.)
            auto pending = std::async(std::launch::async, [this, leftRange = left, depth, &leftTree] {
                return buildRange(leftRange, depth + 1, leftTree);
            });
            const std::uint32_t rightRoot = buildRange(right, depth + 1, rightTree);
            const std::uint32_t leftRoot = pending.get();
            spareThreads_.fetch_add(1);
            leftRef = out.splice(std::move(leftTree), leftRoot);
            rightRef = out.splice(std::move(rightTree), rightRoot);
        } else {
            leftRef = buildRange(left, depth + 1, out);
            rightRef = buildRange(right, depth + 1, out);
        }
        out.nodes[index] = BvhNode{{left.bounds, right.bounds}, {leftRef, rightRef}};
        return index;
    }

    bool takeThread() {
        int spare = spareThreads_.load();
        while (spare > 0) {
            if (spareThreads_.compare_exchange_weak(spare, spare - 1)) return true;
        }
        return false;
    }

    // Clamped before the conversion: bounds near the largest double make (centroid - lo) * scale
    // infinite or NaN, and converting those to int is undefined. NaN goes to bin 0.
    int binOf(double centroid, double lo, double scale) const {
        const double bin = (centroid - lo) * scale;
        if (!(bin > 0.0)) return 0;
        return bin < double(settings_.bins - 1) ? static_cast<int>(bin) : settings_.bins - 1;
    }

    double scaleOf(const Range& r, std::size_t axis) const {
        return settings_.bins / (at(r.centroids.max, axis) - at(r.centroids.min, axis));
    }

    // The cheapest binned split over the three axes (axis -1 when no axis has extent); leaves
    // each axis's bins in `bins` (empty for an axis without extent).
    Split bestSplit(const Range& r, std::array<std::vector<Bin>, 3>& bins) const {
        const auto n = static_cast<std::size_t>(settings_.bins);
        std::array<bool, 3> binned{};
        std::array<double, 3> lo{}, scale{};
        for (std::size_t axis = 0; axis < 3; ++axis) {
            binned[axis] = at(r.centroids.max, axis) - at(r.centroids.min, axis) > 0.0;
            if (!binned[axis]) continue;
            bins[axis].assign(n, Bin{});
            lo[axis] = at(r.centroids.min, axis);
            scale[axis] = scaleOf(r, axis);
        }
        // One pass over the refs fills the bins of all three axes.
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const BuildRef& p = refs_[i];
            for (std::size_t axis = 0; axis < 3; ++axis) {
                if (!binned[axis]) continue;
                Bin& b = bins[axis][static_cast<std::size_t>(binOf(p.centroid[axis], lo[axis], scale[axis]))];
                growBox(b.bounds, p.bounds);
                ++b.count;
            }
        }
        Split best;
        const double area = std::max(r.bounds.area(), 1e-300);
        thread_local std::vector<double> rightArea;
        thread_local std::vector<std::uint32_t> rightCount;
        rightArea.resize(n);
        rightCount.resize(n);
        for (std::size_t axis = 0; axis < 3; ++axis) {
            if (!binned[axis]) continue;
            const std::vector<Bin>& axisBins = bins[axis];
            // Sweep from the right, then from the left, pricing each plane between bins. An empty
            // bin changes neither side: its plane costs what the one before it costs, so it is
            // skipped (the first of equal planes wins either way; the tree is the same).
            Aabb acc;
            std::uint32_t count = 0;
            for (std::size_t b = n - 1; b > 0; --b) {
                if (axisBins[b].count == 0 && b + 1 < n) {
                    rightArea[b] = rightArea[b + 1];
                    rightCount[b] = count;
                    continue;
                }
                growBox(acc, axisBins[b].bounds);
                count += axisBins[b].count;
                rightArea[b] = sweptArea(acc);
                rightCount[b] = count;
            }
            acc = Aabb{};
            count = 0;
            for (std::size_t b = 0; b + 1 < n; ++b) {
                if (axisBins[b].count == 0) continue;
                growBox(acc, axisBins[b].bounds);
                count += axisBins[b].count;
                if (rightCount[b + 1] == 0) continue;
                const double cost = settings_.traversalCost +
                                    settings_.intersectionCost *
                                        (sweptArea(acc) * count + rightArea[b + 1] * rightCount[b + 1]) / area;
                if (best.axis < 0 || cost < best.cost) best = {static_cast<int>(axis), static_cast<int>(b), cost};
            }
        }
        return best;
    }

    // Splits `r` at `split` (by the median when no axis has extent) into two ranges with their boxes.
    std::pair<Range, Range> partition(const Range& r, const Split& split,
                                      const std::array<std::vector<Bin>, 3>& bins) {
        Range left{r.begin, r.begin + (r.end - r.begin) / 2, {}, {}};
        Range right{left.end, r.end, {}, {}};
        if (split.axis >= 0) {
            const auto axis = static_cast<std::size_t>(split.axis);
            const double lo = at(r.centroids.min, axis);
            const double scale = scaleOf(r, axis);
            auto goesLeft = [&](const BuildRef& p) { return binOf(p.centroid[axis], lo, scale) <= split.bin; };
            // Hoare partition; each ref's centroid joins its side's centroid box once.
            std::size_t i = r.begin, j = r.end;
            for (;;) {
                while (i < j && goesLeft(refs_[i])) growPoint(left.centroids, refs_[i++].centroid);
                while (i < j && !goesLeft(refs_[j - 1])) growPoint(right.centroids, refs_[--j].centroid);
                if (i >= j) break;
                std::swap(refs_[i], refs_[j - 1]);
            }
            left.end = right.begin = i;
            // Both sides' boxes are the unions of their bins.
            for (std::size_t b = 0; b < bins[axis].size(); ++b) {
                (int(b) <= split.bin ? left : right).bounds.grow(bins[axis][b].bounds);
            }
            return {left, right};
        }
        for (Range* side : {&left, &right}) {
            for (std::size_t i = side->begin; i < side->end; ++i) {
                side->bounds.grow(refs_[i].bounds);
                growPoint(side->centroids, refs_[i].centroid);
            }
        }
        return {left, right};
    }

    BvhSettings settings_;
    std::vector<BuildRef> refs_;
    std::atomic<int> spareThreads_{0};
};

}  // namespace

Bvh buildBvh(std::span<const Aabb> primitives, const BvhSettings& settings) {
    if (primitives.size() > gpu::kBvhMaxFirst) {
        throw UnsupportedError("BVH: " + std::to_string(primitives.size()) +
                               " primitives exceed the limit of " + std::to_string(gpu::kBvhMaxFirst));
    }
    static_assert(gpu::kBvhMaxLeafSize == 16, "the message below names the largest leaf");
    ensure(settings.maxLeafSize >= 1 && settings.maxLeafSize <= gpu::kBvhMaxLeafSize,
           "BVH max leaf size must be in [1, 16]");
    ensure(settings.bins >= 2, "BVH needs at least 2 bins");
    auto start = std::chrono::steady_clock::now();
    Bvh bvh = Builder(primitives, settings).build();
    bvh.stats.buildMilliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace eclair
