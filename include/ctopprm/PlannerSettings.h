#pragma once

/// \file
/// Named, range-checked settings structs. A settings struct S lists its
/// fields once, in `template <class V> static void forEachField(V &&visit)`,
/// calling visit(SettingField<S, T>{...}) per field; the functions here read
/// and write them by name, so declareParam, scene files, the command line and
/// the benchmarks share one table of names, ranges and defaults.

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ctopprm
{
    /// Settings as text by name, in the order they were given: what scene
    /// files and the command line carry, applied to whichever planner runs.
    using NamedSettings = std::vector<std::pair<std::string, std::string>>;

    /// One field of a settings struct S under its parameter name. Its valid
    /// range is [min, max]; \c suggestion is OMPL's "lo:step:hi" hint for
    /// graphical front ends, a practical part of that range.
    template <typename S, typename T> struct SettingField
    {
        const char *name; ///< parameter name (declareParam, scene files, --set)
        T S::*member;
        double min;
        double max;
        const char *suggestion;
    };

    /// Throws std::invalid_argument naming \p name when \p value is not finite or is outside [min, max].
    void checkSettingRange(const std::string &name, double value, double min, double max);

    /// \p text as a number for setting \p name: the whole text must be one
    /// finite decimal number ("500", "5e2", "0.25"); with \p integral it must
    /// also be a whole number. Throws std::invalid_argument naming the setting
    /// and the text. The one parser of every number a user types; the range
    /// is checked by checkSettingRange().
    double parseSettingNumber(const std::string &name, const std::string &text, bool integral);

    /// \p value as the shortest text that parses back to it exactly.
    std::string formatNumber(double value);

    /// The first field of S called \p name, given to \p visit; false when S has none.
    template <typename S, typename Visitor> bool visitSetting(const std::string &name, Visitor &&visit)
    {
        bool found = false;
        S::forEachField([&](const auto &field) {
            if (!found && name == field.name)
            {
                found = true;
                visit(field);
            }
        });
        return found;
    }

    /// The value of setting \p name parsed strictly from \p text and checked
    /// against \p field's range (which lies within T's, so the cast is exact).
    template <typename S, typename T> T parseSetting(const SettingField<S, T> &field, const std::string &text)
    {
        const double parsed = parseSettingNumber(field.name, text, std::is_integral_v<T>);
        checkSettingRange(field.name, parsed, field.min, field.max);
        return static_cast<T>(parsed);
    }

    /// Whether S has a setting called \p name.
    template <typename S> bool hasSetting(const std::string &name)
    {
        return visitSetting<S>(name, [](const auto &) {});
    }

    /// Sets the field called \p name from its text \p value; throws
    /// std::invalid_argument for an unknown name, a value that is not a
    /// number of the field's type, or one out of range.
    template <typename S> void setSetting(S &settings, const std::string &name, const std::string &value)
    {
        if (!visitSetting<S>(name, [&](const auto &field) { settings.*field.member = parseSetting(field, value); }))
            throw std::invalid_argument("unknown setting '" + name + "'");
    }

    /// Sets every setting of \p named that S has; the others are left to other planners.
    template <typename S> void setKnownSettings(S &settings, const NamedSettings &named)
    {
        for (const auto &[name, value] : named)
            if (hasSetting<S>(name))
                setSetting(settings, name, value);
    }

    /// The value of the field called \p name as text, at full precision;
    /// throws std::invalid_argument when unknown.
    template <typename S> std::string getSetting(const S &settings, const std::string &name)
    {
        std::string text;
        if (!visitSetting<S>(
                name, [&](const auto &field) { text = formatNumber(static_cast<double>(settings.*field.member)); }))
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

    /**
     * \brief The settings every multi-path planner of ctopprm has: how it
     * samples, how it prunes and the UVD resolution. Each planner's settings
     * struct derives from this one and lists these fields first through
     * forEachSharedField(), so their names, defaults and ranges exist once.
     *
     * Defaults are the CTopPRM paper's windows settings (Novosad, Penicka and
     * Vonasek, RA-L 2023, Table I and the authors' configuration files).
     */
    struct MultiPathSettings
    {
        /// Roadmap samples, start and goal included.
        unsigned int samples{500};
        /// Informed sampling: the ellipsoid's major axis is this ratio times the
        /// start-goal distance (unitless).
        double ellipseRatio{3.0};
        /// kappa_s: paths longer than kappa_s x the shortest are pruned (unitless).
        double kappaS{1.5};
        /// Delta d of the UVD check and of shortening, in the state space's
        /// distance units (metres in the scenes); 0 derives it from the space's
        /// state-validity checking resolution.
        double uvdResolution{0.0};
        /// Rejection sampling gives up after this many draws per wanted sample
        /// (and then tries again while the termination condition allows).
        unsigned int samplingAttempts{100};
        /// Seed of the planner's own random numbers; 0 draws one from OMPL's
        /// global generator at each solve.
        unsigned int seed{0};

        /// Visits the shared fields as fields of the derived settings struct S.
        template <typename S, typename Visitor> static void forEachSharedField(Visitor &&visit)
        {
            visit(SettingField<S, unsigned int>{"samples", &S::samples, 3, 1e7, "50:50:10000"});
            visit(SettingField<S, double>{"ellipse_ratio", &S::ellipseRatio, 1.01, 1000, "1.05:0.05:10."});
            visit(SettingField<S, double>{"kappa_s", &S::kappaS, 1, 100, "1.:0.05:5."});
            visit(SettingField<S, double>{"uvd_resolution", &S::uvdResolution, 0, 1e6, "0.:0.01:1."});
            visit(SettingField<S, unsigned int>{"sampling_attempts", &S::samplingAttempts, 1, 1e6, "1:1:1000"});
            visit(SettingField<S, unsigned int>{"seed", &S::seed, 0, 4294967295.0, "0:1:1000"});
        }
    };
} // namespace ctopprm
