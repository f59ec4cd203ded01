#include "pipeline/NeighbourIndex.h"

#include "pipeline/Capacity.h"
#include "pipeline/PointGrid.h"
#include "pipeline/StateDistance.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace ctopprm
{
    class NeighbourIndex::Forest
    {
    public:
        virtual ~Forest() = default;
        virtual void add(const double *values) = 0;
        virtual void reserve(std::size_t count) = 0;
        virtual void nearestK(std::size_t v, std::size_t k, std::vector<Vertex> &out) = 0;
    };

    namespace
    {
        /// A nanoflann k-d tree of the points begin .. begin + count - 1 of
        /// a coordinate array, of any dimension.
        class KdTree
        {
        public:
            KdTree(const std::vector<double> &coordinates, unsigned int dimension, std::size_t begin, std::size_t count)
                : points_{&coordinates, dimension, begin, count}, index_(dimension, points_)
            {}

            /// Appends (squared distance, point) of the k nearest, nearest first.
            void search(const double *query, std::size_t k, std::vector<std::pair<double, Vertex>> &found) const
            {
                indices_.resize(k);
                distances_.resize(k);
                nanoflann::KNNResultSet<double, std::size_t> result(k);
                result.init(indices_.data(), distances_.data());
                index_.findNeighbors(result, query, nanoflann::SearchParams());
                for (std::size_t i = 0; i < result.size(); ++i)
                    found.emplace_back(distances_[i], points_.begin + indices_[i]);
            }

        private:
            /// nanoflann's view of the points.
            struct Points
            {
                const std::vector<double> *coordinates;
                unsigned int dimension;
                std::size_t begin;
                std::size_t count;

                std::size_t kdtree_get_point_count() const { return count; }
                double kdtree_get_pt(std::size_t i, std::size_t d) const
                {
                    return (*coordinates)[(begin + i) * dimension + d];
                }
                template <typename Box> bool kdtree_get_bbox(Box &) const { return false; }
            };

            Points points_; ///< before index_, which keeps a reference to it
            nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Points>, Points, -1, std::size_t>
                index_;
            mutable std::vector<std::size_t> indices_;
            mutable std::vector<double> distances_;
        };

        /// The index of R^2 and R^3: a PointGrid, or a KdTree where the grid
        /// would be crowded. Most points in a clump within a wide span fill
        /// a few cells, each visited whole (a clump of 3,990 points with ten
        /// far away: 7.3 us a query in the grid, 1.6 in the tree); sampled
        /// evenly, as the roadmaps are, a point shares its cell with one or
        /// two others.
        template <int Dim> class GridUnlessCrowded
        {
        public:
            GridUnlessCrowded(const std::vector<double> &coordinates, unsigned int dimension, std::size_t begin,
                              std::size_t count)
                : grid_(std::in_place, coordinates, begin, count)
            {
                if (grid_->crowding() > crowdedCell)
                {
                    grid_.reset();
                    tree_ = std::make_unique<KdTree>(coordinates, dimension, begin, count);
                }
            }

            void search(const double *query, std::size_t k, std::vector<std::pair<double, Vertex>> &found) const
            {
                if (grid_)
                    grid_->search(query, k, found);
                else
                    tree_->search(query, k, found);
            }

        private:
            /// The crowding (PointGrid::crowding()) past which a tree is
            /// faster: about three times what evenly spread points give (the
            /// shipped scenes' roadmaps 2.5 to 3.5).
            static constexpr double crowdedCell = 8.0;

            std::optional<PointGrid<Dim>> grid_;
            std::unique_ptr<KdTree> tree_; ///< when the grid would be crowded
        };
    } // namespace

    /// Full indices of `chunk` points each and one index of the rest, rebuilt
    /// before a query when points were added: no build takes longer than one
    /// of `chunk` points (under a ms), so the termination condition is never
    /// kept waiting, where one index of every point would be rebuilt whole.
    template <typename Index> class NeighbourIndex::ForestOf : public NeighbourIndex::Forest
    {
    public:
        explicit ForestOf(unsigned int dimension) : dimension_(dimension) {}

        void add(const double *values) override
        {
            coordinates_.insert(coordinates_.end(), values, values + dimension_);
            // Out of date either way: a new point, or its points now a full index's.
            tail_.reset();
            if (size() - tailBegin_ < chunk)
                return;
            full_.push_back(std::make_unique<Index>(coordinates_, dimension_, tailBegin_, chunk));
            tailBegin_ += chunk;
        }

        void reserve(std::size_t count) override { reserveMore(coordinates_, count * dimension_); }

        void nearestK(std::size_t v, std::size_t k, std::vector<Vertex> &out) override
        {
            if (!tail_ && size() > tailBegin_)
                tail_ = std::make_unique<Index>(coordinates_, dimension_, tailBegin_, size() - tailBegin_);
            const double *query = &coordinates_[v * dimension_];
            found_.clear();
            for (const auto &index : full_)
                index->search(query, k, found_);
            if (tail_)
                tail_->search(query, k, found_);
            const std::size_t count = std::min(k, found_.size());
            // One index's answer is sorted already; several are merged, ties by vertex.
            if (full_.size() + (tail_ ? 1 : 0) > 1)
                std::partial_sort(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(count), found_.end());
            out.clear();
            for (std::size_t i = 0; i < count; ++i)
                out.push_back(found_[i].second);
        }

    private:
        static constexpr std::size_t chunk = 4096;

        std::size_t size() const { return coordinates_.size() / dimension_; }

        unsigned int dimension_;
        std::vector<double> coordinates_; ///< point i at [i * dimension_, (i + 1) * dimension_)
        std::vector<std::unique_ptr<Index>> full_;
        std::size_t tailBegin_{0};
        std::unique_ptr<Index> tail_; ///< of the points from tailBegin_ on; null when out of date
        std::vector<std::pair<double, Vertex>> found_;
    };

    NeighbourIndex::NeighbourIndex(const Roadmap &roadmap) : roadmap_(roadmap)
    {
        const auto &space = *roadmap.spaceInformation()->getStateSpace();
        if (isPlainRealVectorSpace(space))
        {
            const unsigned int dimension = space.getDimension();
            if (dimension == 2)
                forest_ = std::make_unique<ForestOf<GridUnlessCrowded<2>>>(dimension);
            else if (dimension == 3)
                forest_ = std::make_unique<ForestOf<GridUnlessCrowded<3>>>(dimension);
            else
                forest_ = std::make_unique<ForestOf<KdTree>>(dimension);
            return;
        }
        gnat_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<Vertex>>();
        const auto si = roadmap.spaceInformation();
        gnat_->setDistanceFunction([this, si](const Vertex &a, const Vertex &b) {
            return si->distance(roadmap_.state(a), roadmap_.state(b));
        });
    }

    NeighbourIndex::~NeighbourIndex() = default;

    void NeighbourIndex::add(Vertex v)
    {
        if (v != added_)
            throw std::invalid_argument("NeighbourIndex::add: vertex " + std::to_string(v) +
                                        " added out of order (next is " + std::to_string(added_) + ")");
        ++added_;
        if (forest_)
            forest_->add(roadmap_.state(v)->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        else
            gnat_->add(v);
    }

    void NeighbourIndex::reserve(std::size_t count)
    {
        if (forest_)
            forest_->reserve(count);
    }

    void NeighbourIndex::nearestK(Vertex v, std::size_t k, std::vector<Vertex> &out)
    {
        if (forest_)
            forest_->nearestK(v, k, out);
        else
            gnat_->nearestK(v, k, out);
    }
} // namespace ctopprm
