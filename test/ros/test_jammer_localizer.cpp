// SPDX-License-Identifier: BSD-3-Clause
// rostest: the closed loop of test_closed_loop.cpp with the single-process jammer_localizer (~prefix selects its
// topics); see test_jammer_localizer.test.
#include "test_closed_loop.cpp"
