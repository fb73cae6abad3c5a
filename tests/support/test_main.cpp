// SPDX-License-Identifier: Apache-2.0
// The test programs' main(): GoogleTest's, and TBB's workers joined before the process exits so
// that the leak checker of the sanitizer trees finds only the main thread (renderer/tiles.h).
#include <gtest/gtest.h>

#include "renderer/tiles.h"

int main(int argc, char** argv) {
    specula::WorkerThreads workers;
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
