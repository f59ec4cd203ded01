#include <ctopprm/scene/Scene.h>

#include <stdexcept>

namespace ctopprm::scene
{
    bool AlignedBox::contains(const Eigen::Vector3d &p) const
    {
        return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
    }

    const char *motionCheckName(MotionCheck check)
    {
        return motionCheckNames[static_cast<std::size_t>(check)];
    }

    std::optional<MotionCheck> parseMotionCheck(const std::string &name)
    {
        for (std::size_t i = 0; i < motionCheckNames.size(); ++i)
            if (name == motionCheckNames[i])
                return static_cast<MotionCheck>(i);
        return std::nullopt;
    }

    const Query &Scene::query(const std::string &queryName) const
    {
        std::string known;
        for (const auto &q : queries)
        {
            if (q.name == queryName)
                return q;
            known += (known.empty() ? "" : ", ") + q.name;
        }
        throw std::invalid_argument("scene '" + name + "' has no query '" + queryName + "' (it has: " + known + ")");
    }

    int Scene::lineOf(const std::string &key) const
    {
        const auto it = keyLines.find(key);
        return it == keyLines.end() ? 0 : it->second;
    }

    const Query &Scene::defaultQuery() const
    {
        if (queries.empty())
            throw std::invalid_argument("scene '" + name + "' has no query");
        return queries.front();
    }
} // namespace ctopprm::scene
