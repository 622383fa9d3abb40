-- Sessions (clinical.md "Running a session"): everything needed to interpret the record later.
CREATE TABLE sessions (
    id ${ID},
    patient_id BIGINT NOT NULL REFERENCES patients (id),
    protocol_version_id BIGINT NOT NULL REFERENCES protocol_versions (id),
    therapist_id BIGINT NOT NULL REFERENCES users (id),
    side TEXT NOT NULL CHECK (side IN ('left', 'right')),
    status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'stopped', 'aborted', 'interrupted')),
    started_at TEXT NOT NULL,
    ended_at TEXT,
    rate_hz DOUBLE PRECISION NOT NULL,
    robot_description TEXT NOT NULL,
    software_version TEXT NOT NULL,
    estimator TEXT NOT NULL,
    estimator_parameters TEXT NOT NULL,
    gains TEXT NOT NULL,
    summary TEXT,
    -- The process recording it: a session left 'running' by a dead owner is marked 'interrupted'.
    owner_host TEXT NOT NULL,
    owner_process TEXT NOT NULL,
    heartbeat_at TEXT NOT NULL,
    sample_count BIGINT NOT NULL DEFAULT 0,
    last_t DOUBLE PRECISION
);
CREATE INDEX sessions_patient ON sessions (patient_id, started_at);
CREATE INDEX sessions_status ON sessions (status);

-- Every tick, in chunks of consecutive samples (database/sample_codec.hpp), found per session and
-- time window through t_start / t_end.
CREATE TABLE sample_chunks (
    session_id BIGINT NOT NULL REFERENCES sessions (id),
    first_tick BIGINT NOT NULL,
    last_tick BIGINT NOT NULL,
    sample_count INTEGER NOT NULL,
    t_start DOUBLE PRECISION NOT NULL,
    t_end DOUBLE PRECISION NOT NULL,
    encoding INTEGER NOT NULL,
    data ${BLOB} NOT NULL,
    PRIMARY KEY (session_id, first_tick)
);
CREATE INDEX sample_chunks_window ON sample_chunks (session_id, t_end);

-- Events, alarms, stage changes and the therapist's annotations on the session's timeline.
CREATE TABLE session_events (
    id ${ID},
    session_id BIGINT NOT NULL REFERENCES sessions (id),
    t DOUBLE PRECISION NOT NULL,
    kind TEXT NOT NULL CHECK (kind IN ('event', 'alarm', 'stage', 'annotation')),
    priority TEXT NOT NULL CHECK (priority IN ('none', 'low', 'medium', 'high')),
    text TEXT NOT NULL,
    user_id BIGINT REFERENCES users (id),
    created_at TEXT NOT NULL
);
CREATE INDEX session_events_session ON session_events (session_id, t);
