// SPDX-License-Identifier: Apache-2.0
// check_input_file: regular files pass, with links followed; folders, devices, FIFOs and
// sockets are named; a size over the limit is refused with both numbers.
#include "imaging/input_file.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "imaging/error.h"
#include "support/input_error.h"
#include "support/temp_dir.h"

namespace specula {
namespace {

namespace fs = std::filesystem;
using specula::testing::input_error;
using test_util::TempDir;

TEST(InputFile, RegularFilesPassAndAMissingOneIsLeftToItsReader) {
    TempDir tmp("input-file");
    std::ofstream(tmp.file("a.json")) << "{}";
    fs::create_symlink(tmp.file("a.json"), tmp.file("link.json"));
    EXPECT_NO_THROW(check_input_file(tmp.file("a.json"), "scene file", 2));
    EXPECT_NO_THROW(check_input_file(tmp.file("link.json"), "scene file", 2));
    EXPECT_NO_THROW(check_input_file(tmp.file("none.json"), "scene file", 2));
}

TEST(InputFile, WhatIsNotARegularFileIsNamed) {
    TempDir tmp("input-kinds");
    ASSERT_EQ(mkfifo(tmp.file("fifo").c_str(), 0600), 0);
    fs::create_symlink("/dev/urandom", tmp.file("urandom.png"));
    fs::create_directories(tmp.file("folder"));
    const int s = socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(s, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    const std::string sock = tmp.file("sock");
    ASSERT_LT(sock.size(), sizeof addr.sun_path);
    std::strcpy(addr.sun_path, sock.c_str());
    ASSERT_EQ(bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    const struct {
        std::string path, kind;
    } cases[] = {{tmp.file("fifo"), "is a FIFO"},
                 {tmp.file("urandom.png"), "is a character device"},
                 {"/dev/zero", "is a character device"},
                 {tmp.file("folder"), "is a folder"},
                 {sock, "is a socket"}};
    for (const auto& c : cases) {
        const std::string msg = input_error([&] { check_input_file(c.path, "texture", 1000); });
        EXPECT_EQ(msg, c.path + ": texture: " + c.kind + "; expected a regular file");
    }
    close(s);
}

TEST(InputFile, ASizeOverTheLimitIsRefusedBeforeReading) {
    TempDir tmp("input-size");
    std::ofstream(tmp.file("big.json")) << std::string(101, ' ');
    EXPECT_NO_THROW(check_input_file(tmp.file("big.json"), "case file", 101));
    EXPECT_EQ(input_error([&] { check_input_file(tmp.file("big.json"), "case file", 100); }),
              tmp.file("big.json") + ": case file: 101 bytes; expected at most 100");
}

}  // namespace
}  // namespace specula
