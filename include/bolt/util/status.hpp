#pragma once
// Status and Result<T>: outcomes of file and job input as values (STYLE.md, "errors by layer").
// A failed Status names the file and the field (dataset, key, element) that was wrong, so the
// command boundary can print one line and exit with code 2.
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace bolt
{
class Status
{
public:
    Status() = default;  // ok
    static Status ok() { return {}; }
    /// file: the path the error is about; field: the key/dataset/element; message: what is wrong.
    static Status error(std::string file, std::string field, std::string message)
    {
        Status s;
        s.ok_ = false;
        s.file_ = std::move(file);
        s.field_ = std::move(field);
        s.message_ = std::move(message);
        return s;
    }
    bool isOk() const { return ok_; }
    explicit operator bool() const { return ok_; }
    const std::string &file() const { return file_; }
    const std::string &field() const { return field_; }
    const std::string &message() const { return message_; }
    /// One line: "FILE: FIELD: MESSAGE" (parts that are empty are left out; control characters
    /// written as escapes, at most 2000 characters).
    std::string toString() const;

private:
    bool ok_ = true;
    std::string file_, field_, message_;
};

/// A value or the Status that explains why there is none.
template <typename T>
class Result
{
public:
    Result(T value) : value_(std::move(value)) {}
    Result(Status status) : status_(std::move(status)) {}
    bool isOk() const { return value_.has_value(); }
    explicit operator bool() const { return isOk(); }
    const Status &status() const { return status_; }
    T &value() { return *value_; }
    const T &value() const { return *value_; }
    T &operator*() { return *value_; }
    const T &operator*() const { return *value_; }
    T *operator->() { return &*value_; }
    const T *operator->() const { return &*value_; }

private:
    std::optional<T> value_;
    Status status_;
};
}  // namespace bolt
