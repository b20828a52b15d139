# SPDX-License-Identifier: Apache-2.0
# libFuzzer target of the MATLAB importers.
