"""The clinic server: PostgreSQL schema and roles, home enrolment, and the sync of a home's sessions.

See ``docs/clinic.md``. The home's SQLite database stays the source of truth; the server holds copies that
homes push and the programs therapists set. Least privilege is enforced by the server (row-level security).
"""
