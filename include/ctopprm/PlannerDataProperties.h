#pragma once

/// \file
/// How ctopprm's planners describe what they built in
/// ompl::base::PlannerData::properties: lists of vertex indices as text,
/// space separated (the Benchmark log format forbids "; " and commas).

#include <map>
#include <string>
#include <vector>

namespace ctopprm
{
    /// Property keys of the PlannerData of ctopprm's planners.
    namespace property
    {
        /// What a vertex tag means: one of the vertexTag... values below.
        inline constexpr const char *vertexTag = "vertex tag";
        /// CTopPRM: the tag is the vertex's cluster id, -1 where no cluster reached it.
        inline constexpr const char *vertexTagCluster = "cluster";
        /// The visibility planners: 1 for a guard, 0 for a connector.
        inline constexpr const char *vertexTagGuard = "guard";
        /// The blocking-spheres planner: 1 where a blocking sphere removed the vertex.
        inline constexpr const char *vertexTagBlocked = "blocked";
        /// Roadmap vertex index of each cluster's centroid, in cluster-id order.
        inline constexpr const char *centroidVertices = "centroid vertices";
        /// The cluster graph: pairs of cluster ids, one pair per edge.
        inline constexpr const char *clusterGraphEdges = "cluster graph edges";
    } // namespace property

    /// "3 0 17" from {3, 0, 17}.
    std::string formatIndexList(const std::vector<unsigned int> &indices);

    /// The list stored under \p key, empty when there is none. Throws
    /// std::invalid_argument naming the key when the text is not a list of indices.
    std::vector<unsigned int> parseIndexList(const std::map<std::string, std::string> &properties,
                                             const std::string &key);
} // namespace ctopprm
