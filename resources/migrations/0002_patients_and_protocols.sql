-- Patients (clinical.md "Patients"): archived, never deleted.
CREATE TABLE patients (
    id ${ID},
    mrn TEXT NOT NULL UNIQUE,
    given_name TEXT NOT NULL,
    family_name TEXT NOT NULL,
    birth_date TEXT NOT NULL,
    sex TEXT NOT NULL CHECK (sex IN ('f', 'm', 'x')),
    affected_side TEXT NOT NULL CHECK (affected_side IN ('left', 'right')),
    diagnosis TEXT NOT NULL,
    diagnosis_category TEXT NOT NULL CHECK (diagnosis_category IN ('acl-deficient', 'post-reconstruction', 'other')),
    body_mass_kg DOUBLE PRECISION,
    height_m DOUBLE PRECISION,
    tibia_length_m DOUBLE PRECISION,
    foot_length_m DOUBLE PRECISION,
    notes TEXT NOT NULL,
    consent INTEGER NOT NULL CHECK (consent IN (0, 1)),
    archived INTEGER NOT NULL DEFAULT 0 CHECK (archived IN (0, 1)),
    created_at TEXT NOT NULL,
    updated_at TEXT NOT NULL
);
CREATE INDEX patients_family_name ON patients (family_name);

-- Exercise protocols: shipped templates and clinic-made ones, each with immutable versions (a
-- session records the exact version it ran).
CREATE TABLE protocols (
    id ${ID},
    name TEXT NOT NULL UNIQUE,
    origin TEXT NOT NULL CHECK (origin IN ('template', 'clinic')),
    created_at TEXT NOT NULL
);

CREATE TABLE protocol_versions (
    id ${ID},
    protocol_id BIGINT NOT NULL REFERENCES protocols (id),
    version INTEGER NOT NULL,
    exercise TEXT NOT NULL,
    mode TEXT NOT NULL CHECK (mode IN ('passive', 'active')),
    estimator TEXT NOT NULL CHECK (estimator IN ('auto', 'wls', 'rls')),
    parameters TEXT NOT NULL,
    created_by BIGINT REFERENCES users (id),
    created_at TEXT NOT NULL,
    UNIQUE (protocol_id, version)
);
