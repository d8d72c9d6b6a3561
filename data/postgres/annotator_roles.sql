-- KickLab team server: what an annotator's role may do (docs/team-server.md).
-- Run once per KickLab database by its owner (the role that ran the first `replay import`, which
-- created the tables; it needs CREATEROLE, e.g. `createuser --createrole lead`, or a superuser
-- runs this file), e.g.  psql "postgresql://owner@HOST/kicklab" -f annotator_roles.sql
-- then add one login role per annotator:  CREATE ROLE anna LOGIN IN ROLE kicklab_annotators;
--
-- Annotators read everything and change labels and comments (annotations, annotation_labels,
-- each change with its audit row); they cannot import, delete or alter games, media, events or
-- suggestions, and nobody can change or delete audit rows (a trigger refuses it even for the
-- owner). The owner runs import, sync, run and suggest.

DO $$
BEGIN
  IF NOT EXISTS (SELECT FROM pg_catalog.pg_roles WHERE rolname = 'kicklab_annotators') THEN
    CREATE ROLE kicklab_annotators NOLOGIN;
  END IF;
END
$$;

REVOKE ALL ON ALL TABLES IN SCHEMA public FROM PUBLIC;
GRANT USAGE ON SCHEMA public TO kicklab_annotators;
GRANT SELECT ON ALL TABLES IN SCHEMA public TO kicklab_annotators;
GRANT INSERT, UPDATE (comment, updated_ms) ON annotations TO kicklab_annotators;
GRANT INSERT, DELETE ON annotation_labels TO kicklab_annotators;
GRANT INSERT ON audit TO kicklab_annotators;
GRANT USAGE ON ALL SEQUENCES IN SCHEMA public TO kicklab_annotators;
