// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ImageCompare.hpp
/// Pixel checks of rendered widgets shared by the attitude-view tests.

#include <QImage>

#include <set>

namespace rimu::test {

/// @brief Colours among every other pixel of every other row (a blank image has one).
inline int distinctColours(const QImage& img) {
    std::set<QRgb> colours;
    for (int y = 0; y < img.height(); y += 2) {
        for (int x = 0; x < img.width(); x += 2) {
            colours.insert(img.pixel(x, y));
        }
    }
    return static_cast<int>(colours.size());
}

/// @brief Pixels that differ between `a` and `b` (all of them when the sizes differ).
inline int differingPixels(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) {
        return a.width() * a.height();
    }
    int n = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            n += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return n;
}

}  // namespace rimu::test
