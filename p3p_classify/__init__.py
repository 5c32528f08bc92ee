"""p3p_classify: exact, full-branch classification and solution of the P3P problem."""
