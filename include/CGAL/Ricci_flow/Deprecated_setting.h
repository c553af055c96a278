// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_DEPRECATED_SETTING_H
#define CGAL_RICCI_FLOW_DEPRECATED_SETTING_H

/// \file Deprecated_setting.h
/// The type of the deprecated aliases of settings fields that were renamed to their named
/// parameters' names.

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
A deprecated alias of a setting: the field of the old name, kept for one release. Assigning it
marks it set; the function that reads the settings then takes its value for the setting of the
new name (`check_flow_settings()`, which every flow entry point calls on a copy, also refuses a
conflict: the alias was set and the new field differs both from its default and from the alias). Reading it
gives what was assigned through it, or the default: never the value of the new field.
*/
template <class T>
class Deprecated_setting
{
public:
  /// an alias that was not set, reading as `default_value`
  explicit Deprecated_setting(const T& default_value) : value_(default_value) {}
  /// sets the alias
  Deprecated_setting& operator=(const T& v) { value_ = v; set_ = true; return *this; }
  /// what was assigned, or the default
  operator T() const { return value_; }
  /// what was assigned, or the default
  const T& value() const { return value_; }
  /// true once assigned
  bool is_set() const { return set_; }

private:
  T value_;
  bool set_ = false;
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_DEPRECATED_SETTING_H
