#include <ctopprm/Settings.h>

#include <cmath>
#include <limits>

namespace ctopprm
{
    void checkSettingRange(const char *field, double value, double min, double max)
    {
        if (!std::isfinite(value) || value < min || value > max)
        {
            std::ostringstream msg;
            msg << "setting " << field << ": " << value << " is outside [" << min << ", " << max << "]";
            throw std::invalid_argument(msg.str());
        }
    }

    double parseSettingNumber(const std::string &name, const std::string &text, bool integral)
    {
        std::istringstream in(text);
        in.imbue(std::locale::classic());
        // Read as double so that "1e3" and a sign are seen, then check the domain.
        double value = 0.0;
        in >> value;
        if (in.fail() || !(in >> std::ws).eof())
            throw std::invalid_argument("setting " + name + ": '" + text + "' is not a number");
        if (integral && (!std::isfinite(value) || value != std::floor(value) || value < 0 ||
                         value > static_cast<double>(std::numeric_limits<unsigned int>::max())))
            throw std::invalid_argument("setting " + name + ": '" + text + "' is not a non-negative integer");
        return value;
    }
} // namespace ctopprm
