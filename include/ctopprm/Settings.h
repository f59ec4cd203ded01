#pragma once

/// \file
/// Named, range-checked settings structs. A settings struct S lists its
/// fields once, in `template <class V> static void forEachField(V &&visit)`,
/// calling visit(SettingField<S, T>{...}) per field; these functions then read
/// and write them by name for declareParam, scene files and the command line.

#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ctopprm
{
    /// One field of a settings struct S under its parameter name.
    template <typename S, typename T> struct SettingField
    {
        const char *name; ///< parameter name (declareParam, scene files, --set)
        T S::*member;
        double min;
        double max;
        const char *rangeSuggestion; ///< OMPL's "lo:step:hi"
        const char *description;
    };

    /// Throws std::invalid_argument naming \p field when \p value is not finite or is outside [min, max].
    void checkSettingRange(const char *field, double value, double min, double max);

    /// \p text as a number for setting \p name; with \p integral, a
    /// non-negative integer. Throws std::invalid_argument naming the setting.
    double parseSettingNumber(const std::string &name, const std::string &text, bool integral);

    /// Sets the field called \p name from its text \p value; throws
    /// std::invalid_argument for an unknown name, a value that is not a
    /// number of the field's type, or one out of range.
    template <typename S> void setSetting(S &settings, const std::string &name, const std::string &value)
    {
        bool found = false;
        S::forEachField([&](const auto &field) {
            if (name != field.name)
                return;
            using T = std::remove_reference_t<decltype(settings.*field.member)>;
            const double parsed = parseSettingNumber(name, value, std::is_integral_v<T>);
            checkSettingRange(field.name, parsed, field.min, field.max);
            settings.*field.member = static_cast<T>(parsed);
            found = true;
        });
        if (!found)
            throw std::invalid_argument("unknown setting '" + name + "'");
    }

    /// The value of the field called \p name as text; throws std::invalid_argument when unknown.
    template <typename S> std::string getSetting(const S &settings, const std::string &name)
    {
        std::string text;
        bool found = false;
        S::forEachField([&](const auto &field) {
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

    /// The parameter names of all fields of S, in its order.
    template <typename S> std::vector<std::string> settingNames()
    {
        std::vector<std::string> names;
        S::forEachField([&](const auto &field) { names.emplace_back(field.name); });
        return names;
    }

    /// Throws std::invalid_argument naming the first field of \p settings out of its range.
    template <typename S> void checkRanges(const S &settings)
    {
        S::forEachField([&](const auto &field) {
            checkSettingRange(field.name, static_cast<double>(settings.*field.member), field.min, field.max);
        });
    }
} // namespace ctopprm
