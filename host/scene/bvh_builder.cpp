#include "scene/bvh_builder.h"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "scene/errors.h"

namespace eclair {
namespace {

struct Bin {
    Aabb bounds;
    std::uint32_t count = 0;
};

struct Split {
    int axis = -1;
    int bin = 0;          // primitives in bins [0, bin] go left
    double cost = 0.0;
};

class Builder {
public:
    Builder(std::span<const Aabb> primitives, const BvhSettings& settings)
        : primitives_(primitives), settings_(settings) {
        centroids_.reserve(primitives.size());
        for (const Aabb& b : primitives) centroids_.push_back(b.centre());
        bvh_.order.resize(primitives.size());
        std::iota(bvh_.order.begin(), bvh_.order.end(), 0u);
    }

    Bvh build() {
        if (primitives_.empty()) return std::move(bvh_);
        Aabb all = boundsOfRange(0, primitives_.size());
        rootArea_ = std::max(all.area(), 1e-300);
        auto [ref, bounds] = buildRange(0, primitives_.size(), 0);
        if (gpu::bvhIsLeaf(ref)) {
            // A one-leaf tree still needs a root node: the leaf and an empty slot.
            bvh_.nodes.insert(bvh_.nodes.begin(), BvhNode{{bounds, Aabb{}}, {ref, gpu::kBvhEmptyChild}});
            bvh_.stats.sahCost += settings_.traversalCost;
        }
        bvh_.stats.nodes = bvh_.nodes.size();
        bvh_.stats.meanLeafSize = double(primitives_.size()) / double(bvh_.stats.leaves);
        return std::move(bvh_);
    }

private:
    Aabb boundsOfRange(std::size_t begin, std::size_t end) const {
        Aabb b;
        for (std::size_t i = begin; i < end; ++i) b.grow(primitives_[bvh_.order[i]]);
        return b;
    }

    // Builds [begin, end) of bvh_.order; returns its child reference and bounds.
    std::pair<std::uint32_t, Aabb> buildRange(std::size_t begin, std::size_t end, int depth) {
        const std::size_t count = end - begin;
        Aabb bounds = boundsOfRange(begin, end);
        Aabb centroidBounds;
        for (std::size_t i = begin; i < end; ++i) centroidBounds.grow(centroids_[bvh_.order[i]]);

        // Leaf when SAH says splitting does not pay and the leaf is small enough.
        const double leafCost = settings_.intersectionCost * double(count);
        Split split = count > 1 ? bestSplit(begin, end, bounds, centroidBounds) : Split{};
        bool leaf = count == 1 || (count <= settings_.maxLeafSize &&
                                   (split.axis < 0 || split.cost >= leafCost));
        if (leaf) return {makeLeaf(begin, count, bounds, depth), bounds};

        // Partition by bin, or by the median when all centroids coincide on every axis.
        std::size_t middle = begin + count / 2;
        if (split.axis >= 0) {
            const int axis = split.axis;
            const double lo = centroidBounds.min[axis];
            const double scale = settings_.bins / (centroidBounds.max[axis] - lo);
            auto first = bvh_.order.begin() + static_cast<std::ptrdiff_t>(begin);
            auto last = bvh_.order.begin() + static_cast<std::ptrdiff_t>(end);
            auto it = std::partition(first, last, [&](std::uint32_t p) {
                return binOf(centroids_[p][axis], lo, scale) <= split.bin;
            });
            middle = static_cast<std::size_t>(it - bvh_.order.begin());
            if (middle == begin || middle == end) middle = begin + count / 2;
        }

        // Depth-first: this node first, then the whole left subtree, then the right.
        const auto index = static_cast<std::uint32_t>(bvh_.nodes.size());
        bvh_.nodes.emplace_back();
        bvh_.stats.sahCost += settings_.traversalCost * bounds.area() / rootArea_;
        auto [leftRef, leftBounds] = buildRange(begin, middle, depth + 1);
        auto [rightRef, rightBounds] = buildRange(middle, end, depth + 1);
        bvh_.nodes[index] = BvhNode{{leftBounds, rightBounds}, {leftRef, rightRef}};
        return {index, bounds};
    }

    std::uint32_t makeLeaf(std::size_t first, std::size_t count, const Aabb& bounds, int depth) {
        BvhStats& s = bvh_.stats;
        ++s.leaves;
        s.depth = std::max(s.depth, depth);
        s.maxLeafSize = std::max(s.maxLeafSize, static_cast<std::uint32_t>(count));
        s.sahCost += settings_.intersectionCost * double(count) * bounds.area() / rootArea_;
        return gpu::bvhLeafRef(static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(count));
    }

    // Clamped before the conversion: bounds near the largest double make (centroid - lo) * scale
    // infinite or NaN, and converting those to int is undefined. NaN goes to bin 0.
    int binOf(double centroid, double lo, double scale) const {
        const double bin = (centroid - lo) * scale;
        if (!(bin > 0.0)) return 0;
        return bin < double(settings_.bins - 1) ? static_cast<int>(bin) : settings_.bins - 1;
    }

    // The cheapest binned split over the three axes (axis -1 when no axis has extent).
    Split bestSplit(std::size_t begin, std::size_t end, const Aabb& bounds,
                    const Aabb& centroidBounds) const {
        Split best;
        const double area = std::max(bounds.area(), 1e-300);
        // Scratch reused across nodes (one allocation per build, not per node).
        std::vector<Bin>& bins = bins_;
        std::vector<double>& rightArea = rightArea_;
        std::vector<std::uint32_t>& rightCount = rightCount_;
        bins.resize(static_cast<std::size_t>(settings_.bins));
        rightArea.resize(bins.size());
        rightCount.resize(bins.size());
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = centroidBounds.min[axis];
            const double extent = centroidBounds.max[axis] - lo;
            if (!(extent > 0.0)) continue;
            const double scale = settings_.bins / extent;
            std::fill(bins.begin(), bins.end(), Bin{});
            for (std::size_t i = begin; i < end; ++i) {
                std::uint32_t p = bvh_.order[i];
                Bin& b = bins[static_cast<std::size_t>(binOf(centroids_[p][axis], lo, scale))];
                b.bounds.grow(primitives_[p]);
                ++b.count;
            }
            // Sweep from the right, then from the left, pricing each plane between bins.
            Aabb acc;
            std::uint32_t n = 0;
            for (std::size_t b = bins.size() - 1; b > 0; --b) {
                acc.grow(bins[b].bounds);
                n += bins[b].count;
                rightArea[b] = acc.area();
                rightCount[b] = n;
            }
            acc = Aabb{};
            n = 0;
            for (std::size_t b = 0; b + 1 < bins.size(); ++b) {
                acc.grow(bins[b].bounds);
                n += bins[b].count;
                if (n == 0 || rightCount[b + 1] == 0) continue;
                double cost = settings_.traversalCost +
                              settings_.intersectionCost *
                                  (acc.area() * n + rightArea[b + 1] * rightCount[b + 1]) / area;
                if (best.axis < 0 || cost < best.cost) best = {axis, static_cast<int>(b), cost};
            }
        }
        return best;
    }

    std::span<const Aabb> primitives_;
    BvhSettings settings_;
    std::vector<Vec3> centroids_;
    Bvh bvh_;
    double rootArea_ = 1.0;
    mutable std::vector<Bin> bins_;            // bestSplit scratch
    mutable std::vector<double> rightArea_;
    mutable std::vector<std::uint32_t> rightCount_;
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
