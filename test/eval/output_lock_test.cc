// Copyright 2026 trench_finder developers. Apache-2.0.
#include "trench_finder/eval/output_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace trench_finder::eval {
namespace {

std::string freshFolder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(OutputLock, GivenAHeldLockWhenTakenAgainThenRefusedNamingTheFolderAndThePid) {
  const std::string dir = freshFolder("lock_held");
  OutputLock first;
  std::string error;
  ASSERT_TRUE(OutputLock::acquire(dir + "/main", &first, &error)) << error;
  EXPECT_TRUE(first.held());
  OutputLock second;
  EXPECT_FALSE(OutputLock::acquire(dir + "/main", &second, &error));
  EXPECT_FALSE(second.held());
  EXPECT_EQ(error, "output folder " + dir + " is in use: another trench_finder_batch (pid " +
                       std::to_string(::getpid()) + ") is writing main.* there (lock " + dir +
                       "/main.lock); wait for it to end or give another --out");
  // Other files in the folder (another sweep, another shard) have their own lock.
  OutputLock shard;
  EXPECT_TRUE(OutputLock::acquire(dir + "/main.shard-1-of-2", &shard, &error)) << error;
  first.release();
  EXPECT_TRUE(OutputLock::acquire(dir + "/main", &second, &error)) << error;
}

TEST(OutputLock, GivenAHolderThatDiesWhenTakenThenTheLockIsFree) {
  const std::string dir = freshFolder("lock_dies");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the holder: takes the lock, says so, waits to be killed
    OutputLock lock;
    std::string error;
    const char ok = OutputLock::acquire(dir + "/main", &lock, &error) ? 'y' : 'n';
    (void)!::write(ready[1], &ok, 1);
    for (;;) ::pause();
  }
  char ok = 0;
  ASSERT_EQ(::read(ready[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  OutputLock lock;
  std::string error;
  EXPECT_FALSE(OutputLock::acquire(dir + "/main", &lock, &error));
  EXPECT_NE(error.find("(pid " + std::to_string(child) + ")"), std::string::npos) << error;
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(OutputLock::acquire(dir + "/main", &lock, &error)) << error;
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST(OutputLock, GivenAFolderThatIsNotThereWhenTakenThenAnErrorNamingTheLockFile) {
  OutputLock lock;
  std::string error;
  const std::string stem = ::testing::TempDir() + "lock_no_such_folder/x/main";
  EXPECT_FALSE(OutputLock::acquire(stem, &lock, &error));
  EXPECT_EQ(error.rfind("cannot create the lock file " + stem + ".lock: ", 0), 0u) << error;
}

}  // namespace
}  // namespace trench_finder::eval
