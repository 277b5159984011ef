// GdalSession: what every GDAL call of lib/coastal needs around it. It registers the drivers
// (idempotent; GDAL's driver table is process-wide state owned by GDAL, not by tetfront) and,
// for its lifetime, replaces GDAL's default error handler (which prints to stderr; library code
// must not print) by one that keeps the first error message, so that readers can put it into
// the InputError they throw. The handler stack is per thread, so sessions on different threads
// do not interfere.
#pragma once

#include <string>

#include <cpl_error.h>
#include <gdal.h>

namespace tetfront::coastal::detail {

class GdalSession {
 public:
  GdalSession() {
    GDALAllRegister();
    CPLPushErrorHandlerEx(&GdalSession::collect, this);
  }
  ~GdalSession() { CPLPopErrorHandler(); }
  GdalSession(const GdalSession&) = delete;
  GdalSession& operator=(const GdalSession&) = delete;

  // Whether GDAL reported an error (CE_Failure or worse) in this session.
  bool failed() const { return !message_.empty(); }
  // The first error GDAL reported in this session, or `fallback` when it reported none.
  std::string message_or(const std::string& fallback) const { return message_.empty() ? fallback : message_; }

 private:
  static void CPL_STDCALL collect(CPLErr level, CPLErrorNum, const char* text) {
    auto* self = static_cast<GdalSession*>(CPLGetErrorHandlerUserData());
    if (self && level >= CE_Failure && self->message_.empty()) self->message_ = text && *text ? text : "GDAL error";
  }
  std::string message_;
};

}  // namespace tetfront::coastal::detail
