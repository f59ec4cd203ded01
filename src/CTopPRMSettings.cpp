#include <ctopprm/CTopPRMSettings.h>

namespace ctopprm
{
    void CTopPRMSettings::validate() const
    {
        checkRanges(*this);
        if (minClusters > maxClusters)
            throw std::invalid_argument("setting min_clusters: " + std::to_string(minClusters) +
                                        " is above max_clusters " + std::to_string(maxClusters));
    }
} // namespace ctopprm
