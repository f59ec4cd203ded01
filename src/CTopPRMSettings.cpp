#include <ctopprm/CTopPRMSettings.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace ctopprm
{
    namespace
    {
        template <typename T> T parseNumber(const std::string &name, const std::string &text)
        {
            std::istringstream in(text);
            in.imbue(std::locale::classic());
            // Read as double so that "1e3" and a sign are seen, then check the type's domain.
            double value = 0.0;
            in >> value;
            if (in.fail() || !(in >> std::ws).eof())
                throw std::invalid_argument("setting " + name + ": '" + text + "' is not a number");
            if constexpr (std::is_integral_v<T>)
            {
                if (!std::isfinite(value) || value != std::floor(value) || value < 0 ||
                    value > static_cast<double>(std::numeric_limits<T>::max()))
                    throw std::invalid_argument("setting " + name + ": '" + text + "' is not a non-negative integer");
            }
            return static_cast<T>(value);
        }
    } // namespace

    void checkSettingRange(const char *field, double value, double min, double max)
    {
        if (!std::isfinite(value) || value < min || value > max)
        {
            std::ostringstream msg;
            msg << "setting " << field << ": " << value << " is outside [" << min << ", " << max << "]";
            throw std::invalid_argument(msg.str());
        }
    }

    void CTopPRMSettings::validate() const
    {
        forEachSetting([this](const auto &field) {
            checkSettingRange(field.name, static_cast<double>(this->*field.member), field.min, field.max);
        });
        if (minClusters > maxClusters)
            throw std::invalid_argument("setting min_clusters: " + std::to_string(minClusters) +
                                        " is above max_clusters " + std::to_string(maxClusters));
    }

    void setSetting(CTopPRMSettings &settings, const std::string &name, const std::string &value)
    {
        bool found = false;
        forEachSetting([&](const auto &field) {
            if (name != field.name)
                return;
            using T = std::remove_reference_t<decltype(settings.*field.member)>;
            const T parsed = parseNumber<T>(name, value);
            checkSettingRange(field.name, static_cast<double>(parsed), field.min, field.max);
            settings.*field.member = parsed;
            found = true;
        });
        if (!found)
            throw std::invalid_argument("unknown setting '" + name + "'");
    }

    std::string getSetting(const CTopPRMSettings &settings, const std::string &name)
    {
        std::string text;
        bool found = false;
        forEachSetting([&](const auto &field) {
            if (name != field.name)
                return;
            std::ostringstream out;
            out.imbue(std::locale::classic());
            out << settings.*field.member;
            text = out.str();
            found = true;
        });
        if (!found)
            throw std::invalid_argument("unknown setting '" + name + "'");
        return text;
    }

    std::vector<std::string> settingNames()
    {
        std::vector<std::string> names;
        forEachSetting([&](const auto &field) { names.emplace_back(field.name); });
        return names;
    }
} // namespace ctopprm
