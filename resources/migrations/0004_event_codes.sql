-- Typed session events: what happened as a stable code with its detail value, beside the kind,
-- priority and English text (core/clinical/session_event.hpp). Events recorded before this
-- migration read as code 'unspecified' with their kind and text as they were.
ALTER TABLE session_events ADD COLUMN code TEXT NOT NULL DEFAULT 'unspecified';
ALTER TABLE session_events ADD COLUMN value BIGINT NOT NULL DEFAULT 0;
