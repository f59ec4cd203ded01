#include <ctopprm/PlannerDataProperties.h>

#include <sstream>
#include <stdexcept>

namespace ctopprm
{
    std::string formatIndexList(const std::vector<unsigned int> &indices)
    {
        std::string text;
        for (unsigned int i : indices)
            text += (text.empty() ? "" : " ") + std::to_string(i);
        return text;
    }

    std::vector<unsigned int> parseIndexList(const std::map<std::string, std::string> &properties,
                                             const std::string &key)
    {
        const auto it = properties.find(key);
        if (it == properties.end())
            return {};
        std::istringstream in(it->second);
        std::vector<unsigned int> indices;
        unsigned int i = 0;
        while (in >> i)
            indices.push_back(i);
        if (!in.eof())
            throw std::invalid_argument("parseIndexList: property '" + key + "' is not a list of indices: '" +
                                        it->second + "'");
        return indices;
    }
} // namespace ctopprm
