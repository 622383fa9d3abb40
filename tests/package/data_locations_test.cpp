#include "app/common/clinic_settings.hpp"
#include "app/common/data_locations.hpp"
#include "app/common/program_log.hpp"
#include "tests/support/temporary_directory.hpp"

#include <QSettings>
#include <QString>
#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <pwd.h>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using genu::app::DataLocations;
using genu::test::TemporaryDirectory;
namespace fs = std::filesystem;

// An environment of the given variables only.
genu::app::EnvironmentLookup environment(const std::map<std::string, std::string>& variables)
{
    return [variables](const char* name) -> const char* {
        const auto it = variables.find(name);
        return it == variables.end() ? nullptr : it->second.c_str();
    };
}

unsigned permissions(const fs::path& path)
{
    struct stat info { };
    EXPECT_EQ(::stat(path.c_str(), &info), 0) << path;
    return static_cast<unsigned>(info.st_mode & 0777U);
}

std::string readFile(const fs::path& path)
{
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DataLocations, XdgDirectoriesWinWhenAbsolute)
{
    const DataLocations l = genu::app::dataLocations(environment(
        {{"HOME", "/home/ana"}, {"XDG_DATA_HOME", "/srv/data"}, {"XDG_STATE_HOME", "/srv/state"}}));
    EXPECT_EQ(l.dataDirectory, fs::path("/srv/data/genu"));
    EXPECT_EQ(l.stateDirectory, fs::path("/srv/state/genu"));
    EXPECT_EQ(l.databaseFile(), fs::path("/srv/data/genu/genu.sqlite"));
    EXPECT_EQ(l.logDirectory(), fs::path("/srv/state/genu"));
}

TEST(DataLocations, HomeDefaultsWhenXdgUnsetEmptyOrRelative)
{
    // The XDG specification: a relative path in these variables is invalid and ignored.
    for (const auto& xdg : std::map<std::string, std::string>{
             {"XDG_DATA_HOME", ""}, {"XDG_STATE_HOME", "relative/state"}}) {
        const DataLocations l = genu::app::dataLocations(environment({{"HOME", "/home/ana"}, xdg}));
        EXPECT_EQ(l.dataDirectory, fs::path("/home/ana/.local/share/genu")) << xdg.first;
        EXPECT_EQ(l.stateDirectory, fs::path("/home/ana/.local/state/genu")) << xdg.first;
    }
}

TEST(DataLocations, PasswdHomeWhenHomeIsUnset)
{
    const passwd* entry = ::getpwuid(::getuid());
    ASSERT_NE(entry, nullptr);
    const DataLocations l = genu::app::dataLocations(environment({}));
    EXPECT_EQ(l.databaseFile(), fs::path(entry->pw_dir) / ".local/share/genu/genu.sqlite");
}

TEST(CreatePrivateDirectory, CreatesMissingParentsOwnerOnlyAndKeepsExistingOnes)
{
    const TemporaryDirectory dir;
    ::chmod(dir.path().c_str(), 0755);
    const fs::path target = fs::path(dir.path()) / "share" / "genu";
    genu::app::createPrivateDirectory(target);
    EXPECT_TRUE(fs::is_directory(target));
    EXPECT_EQ(permissions(target), 0700U);
    EXPECT_EQ(permissions(target.parent_path()), 0700U);
    EXPECT_EQ(permissions(dir.path()), 0755U);
    genu::app::createPrivateDirectory(target); // already there: nothing to do
    EXPECT_EQ(permissions(target), 0700U);
}

TEST(CreatePrivateDirectory, ThrowsNamingTheDirectoryWhenAFileIsInTheWay)
{
    const TemporaryDirectory dir;
    std::ofstream(dir.file("genu")) << "not a directory";
    try {
        genu::app::createPrivateDirectory(dir.file("genu"));
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(dir.file("genu")), std::string::npos) << e.what();
    }
    EXPECT_THROW(
        genu::app::createPrivateDirectory(dir.file("genu") + "/below"), std::runtime_error);
}

TEST(DefaultDatabaseUrl, UsersFileWithoutAConfiguredServer)
{
    const TemporaryDirectory dir;
    const QSettings settings(QString::fromStdString(dir.file("Genu.conf")), QSettings::IniFormat);
    DataLocations l;
    l.dataDirectory = "/home/ana/.local/share/genu";
    EXPECT_EQ(
        genu::app::defaultDatabaseUrl(settings, l), "/home/ana/.local/share/genu/genu.sqlite");
}

TEST(DefaultDatabaseUrl, ConfiguredServerWins)
{
    const TemporaryDirectory dir;
    std::ofstream(dir.file("Genu.conf"))
        << "[database]\nurl = \"postgresql://genu@db.clinic.example/genu?sslmode=verify-full\"\n";
    const QSettings settings(QString::fromStdString(dir.file("Genu.conf")), QSettings::IniFormat);
    DataLocations l;
    l.dataDirectory = "/home/ana/.local/share/genu";
    EXPECT_EQ(genu::app::defaultDatabaseUrl(settings, l),
        "postgresql://genu@db.clinic.example/genu?sslmode=verify-full");
}

TEST(DefaultDatabaseUrl, BlankSettingMeansTheUsersFile)
{
    const TemporaryDirectory dir;
    std::ofstream(dir.file("Genu.conf")) << "[database]\nurl = \"  \"\n";
    const QSettings settings(QString::fromStdString(dir.file("Genu.conf")), QSettings::IniFormat);
    DataLocations l;
    l.dataDirectory = "/data/genu";
    EXPECT_EQ(genu::app::defaultDatabaseUrl(settings, l), "/data/genu/genu.sqlite");
}

// Restores spdlog's default logger after a test that replaces it.
class ProgramLog : public ::testing::Test {
protected:
    void TearDown() override { spdlog::set_default_logger(saved_); }

private:
    std::shared_ptr<spdlog::logger> saved_ = spdlog::default_logger();
};

TEST_F(ProgramLog, WritesInfoLinesToTheRotatingFileAtOnce)
{
    const TemporaryDirectory dir;
    DataLocations l;
    l.stateDirectory = fs::path(dir.path()) / "state" / "genu";
    const fs::path file = genu::app::installProgramLog("genu-test", l);
    EXPECT_EQ(file, l.stateDirectory / "genu-test.log");
    spdlog::info("session {} started", 7);
    spdlog::debug("below the level: not written");
    // No flush call: flush_on(info) must have written the line already.
    const std::string text = readFile(file);
    EXPECT_NE(text.find("session 7 started"), std::string::npos) << text;
    EXPECT_EQ(text.find("below the level"), std::string::npos) << text;
    EXPECT_EQ(permissions(l.stateDirectory), 0700U);
}

TEST_F(ProgramLog, StandardErrorAloneWhenTheDirectoryCannotBeMade)
{
    const TemporaryDirectory dir;
    std::ofstream(dir.file("state")) << "a file where the directory should be";
    DataLocations l;
    l.stateDirectory = fs::path(dir.path()) / "state" / "genu";
    EXPECT_TRUE(genu::app::installProgramLog("genu-test", l).empty());
    EXPECT_EQ(spdlog::default_logger()->name(), "genu-test");
    EXPECT_EQ(spdlog::default_logger()->sinks().size(), 1U);
    EXPECT_NO_THROW(spdlog::warn("still logged"));
}

TEST(ShippedResource, SourceCheckoutPathWhenNotInstalled)
{
    // The test program is in the build tree, with no share/genu/ beside it.
    EXPECT_EQ(genu::app::shippedResource("hardware/upv-pci1720-pci1784.json"),
        fs::path("resources/hardware/upv-pci1720-pci1784.json"));
}

} // namespace
