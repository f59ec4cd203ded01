#include <ctopprm/PlannerSettings.h>

#include <charconv>
#include <cmath>
#include <locale>
#include <sstream>

namespace ctopprm
{
    void checkSettingRange(const std::string &name, double value, double min, double max)
    {
        if (!std::isfinite(value) || value < min || value > max)
            throw std::invalid_argument("setting " + name + ": " + formatNumber(value) + " is outside [" +
                                        formatNumber(min) + ", " + formatNumber(max) + "]");
    }

    double parseSettingNumber(const std::string &name, const std::string &text, bool integral)
    {
        std::istringstream in(text);
        in.imbue(std::locale::classic());
        // Read as double so that "5e2" and a sign are seen whole, then check the domain.
        double value = 0.0;
        in >> value;
        if (text.empty() || in.fail() || !(in >> std::ws).eof())
            throw std::invalid_argument("setting " + name + ": '" + text + "' is not a number");
        if (!std::isfinite(value))
            throw std::invalid_argument("setting " + name + ": '" + text + "' is not a finite number");
        if (integral && value != std::floor(value))
            throw std::invalid_argument("setting " + name + ": '" + text + "' is not a whole number");
        return value;
    }

    std::string formatNumber(double value)
    {
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
        return std::string(buffer, result.ptr);
    }
} // namespace ctopprm
