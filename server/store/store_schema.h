#pragma once
// The job store's SQLite schema (internal to the store): one migration per version, applied in
// order when a store opens its database, each version recorded in the schema_version table.

#include <SQLiteCpp/Database.h>

namespace hotbed::server::store_detail {

/// Brings `db` to the latest schema version this build knows, in one immediate transaction.
/// Throws (SQLite::Exception, std::runtime_error) when SQLite fails or the database is at a
/// newer version than this build.
void migrate_to_latest(SQLite::Database& db);

}  // namespace hotbed::server::store_detail
