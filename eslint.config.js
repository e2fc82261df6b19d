// ESLint (flat config): three.js's own code style (eslint-config-mdcs, the rules three.js's
// eslint.config.js spreads), typescript-eslint's recommended rules for the TypeScript, and a
// 140-character line limit. `npm test` runs it first (`npm run lint`).
import js from '@eslint/js';
import mdcs from 'eslint-config-mdcs';
import { defineConfig } from 'eslint/config';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default defineConfig( [

	{
		name: 'not ours or generated',
		ignores: [ 'dist/**', 'dist-examples/**', 'docs-site/**',
			// The guides show these files verbatim (tests/unit/readme.test.ts), as a reader copies them.
			'tests/snippets/**', 'node_modules/**', 'test-results/**', 'playwright-report/**', 'public/**' ],
	},

	js.configs.recommended,
	tseslint.configs.recommended,

	{
		name: 'three.js style',
		files: [ '**/*.ts', '**/*.tsx', '**/*.js', '**/*.mjs' ],
		languageOptions: {
			ecmaVersion: 2022,
			sourceType: 'module',
			parserOptions: { ecmaFeatures: { jsx: true } },
			globals: { ...globals.browser, ...globals.node },
		},
		rules: {
			...mdcs.rules,
			// As three.js's eslint.config.js sets them on top of mdcs.
			'quotes': [ 'error', 'single' ],
			'prefer-const': [ 'error', { destructuring: 'any', ignoreReadBeforeAssign: false } ],
			'no-throw-literal': 'error',
			'no-duplicate-imports': [ 'error', { allowSeparateTypeImports: true } ],
			'prefer-spread': 'error',
			// A tab counts as one character. Test titles and regular expressions are exempt: the runner
			// prints a title whole, and a test's expected message or a GLSL anchor split with + can no
			// longer be found by searching for the text it matches.
			'max-len': [ 'error', {
				code: 140, tabWidth: 1, ignoreUrls: true, ignoreRegExpLiterals: true, ignoreTemplateLiterals: true, ignoreStrings: true,
				ignorePattern: '^\\s*(await )?(it|test|describe)(\\.\\w+)*\\( [\'`]',
			} ],
			// TypeScript checks names and unused locals itself (tsconfig: strict, noUnusedLocals).
			'no-undef': 'off',
			'no-unused-vars': 'off',
			'@typescript-eslint/no-unused-vars': [ 'error', { caughtErrors: 'none', argsIgnorePattern: '^_' } ],
		},
	},

] );
