"""Records and files: the JSON record of a result (the batch format) and the JSON-lines runner.

May import: everything below it (``errors`` ... ``geometry``); never ``cli``.
"""
