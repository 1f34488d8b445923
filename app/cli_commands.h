#pragma once
#include <memory>
#include <string>
#include <vector>

#include "swaylab/storage/study.h"

namespace swaylab::cli {
int cmdSimulate(const std::vector<std::string>& args);
int cmdConvert(const std::vector<std::string>& args);
int cmdDemo(const std::vector<std::string>& args);
int cmdPatients(const std::vector<std::string>& args);
int cmdImport(const std::vector<std::string>& args);
int cmdTrials(const std::vector<std::string>& args);
int cmdRecord(const std::vector<std::string>& args);
int cmdDevices(const std::vector<std::string>& args);
int cmdBatch(const std::vector<std::string>& args);
int cmdStudy(const std::vector<std::string>& args);
/// The patient a --patient value names: an MRN, else a numeric id; a UsageError-free runtime_error
/// naming `command` and the value when there is none.
Patient findPatient(const Study& study, const std::string& command, const std::string& value);
/// Opens the study at `dir` and says on stderr, one line each, what could not be recovered from
/// its journal (a journal set aside as unreadable, or kept because storing it failed).
std::unique_ptr<Study> openStudy(const QString& dir);
}  // namespace swaylab::cli
