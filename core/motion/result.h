#pragma once
/// Error reporting of the motion library: a failed plan says which parameter was refused, its value
/// and why, so the operator can fix the input ("maxVelocity = -1: must be finite and > 0").
///
/// Result<T> is a small stand-in for C++23 std::expected: either a value or a MotionError. Planning
/// functions return it instead of throwing, so the control thread can refuse a move without
/// exceptions, and a refused plan can never leak NaN into a trajectory.

#include <optional>
#include <string>
#include <utility>

namespace deltapick::motion {

struct MotionError
{
    std::string parameter; ///< name of the refused parameter, e.g. "maxVelocity" or "distance[2]"
    double value = 0.0;    ///< its value (NaN is printed as "nan")
    std::string reason;    ///< why, e.g. "must be finite and > 0"

    /// "parameter = value: reason".
    [[nodiscard]] std::string message() const;
};

template <typename T>
class Result
{
public:
    Result(T value) // NOLINT(google-explicit-constructor): implicit, like std::expected
        : m_value(std::move(value))
    {
    }
    Result(MotionError error) // NOLINT(google-explicit-constructor)
        : m_error(std::move(error))
    {
    }

    [[nodiscard]] bool ok() const { return m_value.has_value(); }
    explicit operator bool() const { return ok(); }

    /// The value; only valid when ok().
    [[nodiscard]] const T &value() const & { return *m_value; }
    [[nodiscard]] T &value() & { return *m_value; }
    [[nodiscard]] T &&value() && { return std::move(*m_value); }
    [[nodiscard]] const T &operator*() const & { return *m_value; }
    [[nodiscard]] const T *operator->() const { return &*m_value; }

    /// The error; empty fields when ok().
    [[nodiscard]] const MotionError &error() const { return m_error; }
    /// error().message(), or an empty string when ok().
    [[nodiscard]] std::string message() const { return ok() ? std::string() : m_error.message(); }

private:
    std::optional<T> m_value;
    MotionError m_error;
};

/// An error when `value` is not finite and > 0, else nullopt.
[[nodiscard]] std::optional<MotionError> requirePositive(const std::string &parameter, double value);
/// An error when `value` is not finite and ≥ 0, else nullopt.
[[nodiscard]] std::optional<MotionError> requireNonNegative(const std::string &parameter, double value);
/// An error when `value` is not finite, else nullopt.
[[nodiscard]] std::optional<MotionError> requireFinite(const std::string &parameter, double value);

} // namespace deltapick::motion
